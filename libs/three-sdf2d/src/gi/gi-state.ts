import type { Texture, Vector2, WebGLRenderer } from 'three';
import type { FieldTextures } from '../materials/light-material.js';
import type { LightSums } from '../materials/shading-material.js';
import type { SdfFrameStats } from '../settings.js';
import { EmitterTable } from './emitters.js';
import { type CascadeListener, type GiLight, GiPass, type GiSettings } from './gi-pass.js';

/** What the light pass takes from GI each frame (both absent when GI is off). */
export interface GiLightInputs {
  readonly emission: Texture | null;
  readonly globalIllumination: ((sums: LightSums) => GiLight | null) | undefined;
}

/** Said once per renderer when GI is asked for where it cannot run. */
export const GI_UNAVAILABLE_WARNING =
  'three-sdf2d: globalIllumination needs float render targets (EXT_color_buffer_float), which this ' +
  'context lacks; GI is unavailable and the scene is drawn with direct light only.';

/**
 * The renderer's GI mode: whether its GPU objects were built with emission (the distance
 * programs write an emission attachment only then), and the GI pass and emitter table of that
 * build. GI needs float targets; without them it stays off with one clear warning.
 */
export class GiState {
  pass: GiPass | null = null;
  emitters: EmitterTable | null = null;
  /** The current GPU objects were built for GI. */
  built = false;
  private warned = false;

  constructor(
    /** Float render targets exist (the field is half float). */
    readonly available: boolean,
    private readonly warn: (message: string) => void = (m) => console.warn(m),
  ) {}

  /** True when the GPU objects must be rebuilt to honour `requested` (they are built per mode). */
  needsRebuild(requested: boolean): boolean {
    if (requested && !this.available && !this.warned) {
      this.warned = true;
      this.warn(GI_UNAVAILABLE_WARNING);
    }
    const wanted = requested && this.available;
    if (wanted === this.built) return false;
    this.built = wanted;
    return true;
  }

  /** Creates the GI pass and emitter table when built for GI (part of the renderer's build). */
  create(onCascade: CascadeListener | null = null): void {
    if (!this.built) return;
    this.pass = new GiPass();
    this.pass.onCascade = onCascade;
    this.emitters = new EmitterTable();
  }

  compile(renderer: WebGLRenderer): Promise<unknown> {
    return this.pass?.compile(renderer) ?? Promise.resolve();
  }

  /**
   * The light pass's GI inputs for one frame: the field's emission, and a hook that runs the
   * cascades between the light sums and the shading.
   */
  lightInputs(
    renderer: WebGLRenderer,
    field: FieldTextures,
    emission: Texture | null,
    outputWidth: number,
    settings: GiSettings & { readonly giIntensity: number },
    viewOrigin: Vector2,
  ): GiLightInputs {
    const pass = this.pass;
    return {
      emission,
      globalIllumination: pass
        ? (lightSums) =>
            emission
              ? pass.render(
                  renderer,
                  { field, emission, lightSums, outputWidth, viewOrigin, settings },
                  settings.giIntensity,
                )
              : null
        : undefined,
    };
  }

  /** Draw calls of the last frame's GI. */
  get draws(): number {
    return this.pass?.draws ?? 0;
  }

  /** Copies the last frame's GI numbers into `stats`. */
  report(stats: SdfFrameStats): void {
    const layout = this.pass?.layout ?? null;
    stats.giCascades = layout?.count ?? 0;
    stats.giProbesX = layout?.probesX ?? 0;
    stats.giProbesY = layout?.probesY ?? 0;
  }

  dispose(): void {
    this.pass?.dispose();
    this.emitters?.dispose();
    this.pass = null;
    this.emitters = null;
  }
}
