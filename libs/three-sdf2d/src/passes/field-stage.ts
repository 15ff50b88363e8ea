import { type DataTexture, Vector2, type WebGLRenderer } from 'three';
import type { ViewTransform } from '../coordinates.js';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import type { Shape } from '../drawables/shape.js';
import type { EmitterTable } from '../gi/emitters.js';
import type { FieldTextures } from '../materials/light-material.js';
import type { SdfFrameStats, SdfSettings } from '../settings.js';
import { createPaletteTexture, createValueNoiseTexture, updatePalette } from '../textures/cpu-textures.js';
import { DistancePass } from './distance-pass.js';
import { DistancePlanner } from './distance-plan.js';
import { FieldTarget } from './field-target.js';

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
  private readonly fieldSize = new Vector2();

  constructor(
    maxUniforms: number,
    byteField: boolean,
    /** Build for GI: the field gets an emission attachment the distance programs write. */
    emission: boolean,
    paletteSize: number,
    types: Iterable<ShapeDescriptor>,
    /** Called when variants compiled in the background after a frame are ready. */
    private readonly onCompiled: () => void,
  ) {
    this.field = new FieldTarget(byteField, emission);
    this.distance = new DistancePass(maxUniforms, byteField, emission);
    this.planner = new DistancePlanner(this.distance.programs);
    this.palette = createPaletteTexture(paletteSize);
    this.distance.programs.frame.setPalette(this.palette, paletteSize);
    for (const t of types) this.register(t);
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
   * Plans `shapes` into tiles and draws the field; `emitters` (GI mode) collects the emissive
   * shapes. Variants first needed this frame compile in the background (tiles used ready ones).
   */
  draw(
    renderer: WebGLRenderer,
    shapes: Iterable<Shape>,
    view: ViewTransform,
    settings: SdfSettings,
    stats: SdfFrameStats,
    emitters: EmitterTable | null,
  ): void {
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

  /** The memoised field as the lighting and GI passes read it. */
  textures(view: ViewTransform, settings: SdfSettings): FieldTextures {
    const field = this.field;
    this.fieldSize.set(field.target.width, field.target.height);
    return {
      color: field.color,
      distance: field.distance,
      relief: field.relief,
      hasRelief: this.planFlags.relief,
      hasHeights: this.planFlags.heights,
      used: field.used,
      size: this.fieldSize,
      decodeScale: this.distance.decodeScale,
      viewSize: view.size,
      clampDistance: this.distance.programs.frame.clamp,
      inverted: settings.isWorldInverted,
    };
  }

  get draws(): number {
    return this.distance.draws;
  }

  dispose(): void {
    this.field.dispose();
    this.distance.dispose();
    this.palette.dispose();
    this.noise?.dispose();
    this.noise = null;
  }
}
