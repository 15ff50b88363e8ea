import type { SdfFrameStats } from '../settings.js';
import { EmitterTable } from './emitters.js';
import type { CascadeLayout } from './layout.js';

/** Said once per renderer when GI is asked for where it cannot run. */
export const GI_UNAVAILABLE_WARNING =
  'three-sdf2d: globalIllumination needs float render targets (EXT_color_buffer_float), which this ' +
  'context lacks; GI is unavailable and the scene is drawn with direct light only.';

/**
 * The renderer's GI mode: whether its GPU objects were built with emission (the distance
 * programs write an emission attachment only then), and the emitter table of that build (the GI
 * stage itself comes from the backend). GI needs float targets; without them it stays off with
 * one clear warning.
 */
export class GiState {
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

  /** Creates the emitter table when built for GI (part of the renderer's build). */
  create(): void {
    if (this.built) this.emitters = new EmitterTable();
  }

  /** Copies the last frame's GI numbers into `stats` (`layout` null: GI did not run). */
  report(stats: SdfFrameStats, layout: CascadeLayout | null): void {
    stats.giCascades = layout?.count ?? 0;
    stats.giProbesX = layout?.probesX ?? 0;
    stats.giProbesY = layout?.probesY ?? 0;
  }

  dispose(): void {
    this.emitters?.dispose();
    this.emitters = null;
  }
}
