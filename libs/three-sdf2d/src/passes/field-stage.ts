import { type DataTexture, Vector2, type WebGLRenderer } from 'three';
import type { ViewTransform } from '../coordinates.js';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import type { Shape } from '../drawables/shape.js';
import type { FieldTextures, Writable } from '../frame.js';
import type { EmitterTable } from '../gi/emitters.js';
import type { SdfFrameStats, SdfSettings } from '../settings.js';
import { createPaletteTexture, createValueNoiseTexture, updatePalette } from '../textures/cpu-textures.js';
import { DistancePass } from './distance-pass.js';
import { DistancePlanner } from './distance-plan.js';
import { FieldTarget } from './field-target.js';

/** One frame's input of {@link FieldStage.render}. */
export interface FieldInput {
  readonly shapes: Iterable<Shape>;
  readonly view: ViewTransform;
  readonly settings: SdfSettings;
  /** Field resolution in texels. */
  readonly width: number;
  readonly height: number;
  /** GI builds: collects the emissive shapes (null: no GI). */
  readonly emitters: EmitterTable | null;
  /** The plan's numbers are copied here. */
  readonly stats: SdfFrameStats;
}

/** Options of {@link FieldStage}. */
export interface FieldStageOptions {
  /** Fragment uniform vectors of the context (caps a variant's size). */
  readonly maxUniforms: number;
  /** Store the field as companded bytes (no float render targets). */
  readonly byteField: boolean;
  /** Build for GI: the field gets an emission attachment the distance programs write. */
  readonly emission: boolean;
  readonly paletteSize: number;
  /** Shape types whose variants are queued at once. */
  readonly types: Iterable<ShapeDescriptor>;
  /** Called when variants compiled in the background after a frame are ready. */
  readonly onCompiled: () => void;
}

/**
 * The renderer's first stage: plans the visible shapes into tiles and draws the memoised field
 * (with the palette and the shapes' textures), and hands the field to the light and GI passes.
 */
export class FieldStage {
  readonly field: FieldTarget;
  readonly distance: DistancePass;
  private readonly planner: DistancePlanner;
  private readonly palette: DataTexture;
  private noise: DataTexture | null = null;
  /** Some visible shape had a relief / a finite height in the last distance pass. */
  private readonly planFlags = { relief: false, heights: false };

  readonly name = 'three-sdf2d.field';
  private readonly onCompiled: () => void;

  constructor(options: FieldStageOptions) {
    const { byteField, emission, paletteSize } = options;
    this.onCompiled = options.onCompiled;
    this.field = new FieldTarget(byteField, emission);
    this.distance = new DistancePass(options.maxUniforms, byteField, emission);
    this.planner = new DistancePlanner(this.distance.programs);
    this.palette = createPaletteTexture(paletteSize);
    this.distance.programs.frame.setPalette(this.palette, paletteSize);
    for (const t of options.types) this.register(t);
  }

  /** Queues the shader variants `descriptor` needs. */
  register(descriptor: ShapeDescriptor): void {
    this.distance.programs.register(descriptor);
  }

  /** Compiles every queued distance variant. */
  compile(renderer: WebGLRenderer): Promise<unknown> {
    return this.distance.compile(renderer, this.field);
  }

  /**
   * Plans the input's shapes into tiles and draws the field at `width × height` texels; the GI
   * build's emitter table collects the emissive shapes. `output` receives the field's record.
   * Variants first needed this frame compile in the background (tiles used ready ones).
   */
  render(renderer: WebGLRenderer, input: FieldInput, output: Writable<FieldTextures>): void {
    const { shapes, view, settings, stats, emitters } = input;
    this.field.resize(input.width, input.height);
    const frame = this.distance.programs.frame;
    updatePalette(this.palette, settings.palette);
    for (const name of frame.textureNames()) frame.setTexture(name, this.textureFor(settings, name));
    emitters?.begin();
    const plan = this.planner.plan(shapes, view, settings, this.field.used.x, emitters);
    if (emitters) {
      emitters.end();
      frame.u_emitters.value = emitters.texture;
    }
    this.distance.render(renderer, plan, this.field);
    this.planFlags.relief = plan.relief;
    this.planFlags.heights = plan.heights;
    Object.assign(stats, plan.stats);
    stats.chunkedTiles = this.distance.chunkedTiles;
    stats.uploadedBytes = this.distance.uploadedBytes;
    stats.distanceWidth = this.field.used.x;
    stats.distanceHeight = this.field.used.y;
    const programs = this.distance.programs;
    stats.variantsPending = programs.pendingCount;
    stats.variantsReady = programs.variants.size - stats.variantsPending;
    this.describe(view, settings, output);
    if (!programs.hasQueued) return;
    this.compile(renderer).then(
      () => this.onCompiled(),
      // A lost context rejects pending compiles; the renderer's rebuild() recompiles everything.
      () => undefined,
    );
  }

  private textureFor(settings: SdfSettings, name: string) {
    const given = settings.textures[name];
    if (given) return given;
    this.noise ??= createValueNoiseTexture();
    return this.noise;
  }

  /** A record for {@link render}'s output. */
  createOutput(): Writable<FieldTextures> {
    const field = this.field;
    return {
      color: field.color,
      distance: field.distance,
      relief: field.relief,
      emission: field.emission,
      hasRelief: false,
      hasHeights: false,
      used: field.used,
      size: new Vector2(1, 1),
      decodeScale: 1,
      viewSize: new Vector2(1, 1),
      clampDistance: 1,
      inverted: false,
    };
  }

  /** Writes the memoised field as the light, GI and shading stages read it into `out`. */
  private describe(view: ViewTransform, settings: SdfSettings, out: Writable<FieldTextures>): void {
    const field = this.field;
    // Render targets keep their textures when they grow; the record is refreshed anyway.
    out.color = field.color;
    out.distance = field.distance;
    out.relief = field.relief;
    out.emission = field.emission;
    out.hasRelief = this.planFlags.relief;
    out.hasHeights = this.planFlags.heights;
    out.used = field.used;
    (out.size as Vector2).set(field.target.width, field.target.height);
    out.decodeScale = this.distance.decodeScale;
    (out.viewSize as Vector2).copy(view.size);
    out.clampDistance = this.distance.programs.frame.clamp;
    out.inverted = settings.isWorldInverted;
  }

  get draws(): number {
    return this.distance.draws;
  }

  get uploadedBytes(): number {
    return this.distance.uploadedBytes;
  }

  dispose(): void {
    this.field.dispose();
    this.distance.dispose();
    this.palette.dispose();
    this.noise?.dispose();
    this.noise = null;
  }
}
