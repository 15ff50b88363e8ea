import {
  type DataTexture,
  EventDispatcher,
  SRGBColorSpace,
  Vector2,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';
import { ViewTransform } from './coordinates.js';
import type { ShapeDescriptor } from './drawables/descriptor.js';
import type { Shape } from './drawables/shape.js';
import type { GiLight } from './gi/gi-pass.js';
import { GiState } from './gi/gi-state.js';
import type { LightDescriptor } from './lights/descriptor.js';
import { Light } from './lights/descriptor.js';
import { circleLightDescriptor, flashlightDescriptor } from './lights/lights.js';
import {
  directionalLightDescriptor,
  lineLightDescriptor,
  spotLightDescriptor,
} from './lights/more-lights.js';
import type { FieldTextures } from './materials/light-material.js';
import type { LightSums } from './materials/shading-material.js';
import { DistancePass } from './passes/distance-pass.js';
import { DistancePlanner } from './passes/distance-plan.js';
import { FieldTarget, resolveFieldEncoding } from './passes/field-target.js';
import { LightsPass } from './passes/lights-pass.js';
import {
  defaultSettings,
  emptyStats,
  type FieldEncoding,
  type SdfFrameStats,
  type SdfRendererOptions,
  type SdfSettings,
} from './settings.js';
import { createPaletteTexture, createValueNoiseTexture, updatePalette } from './textures/cpu-textures.js';

/** Anything `add()` accepts. */
export type Drawable = Shape | Light;

/** Events of {@link SdfRenderer}. */
export interface SdfRendererEventMap {
  /** Every queued shader variant finished compiling. */
  compiled: object;
  /** Just before a frame's GL work starts (GPU timers hook here). */
  beforerender: object;
  /** The distance pass was submitted and the lighting pass is next (per-pass GPU timers). */
  afterdistance: object;
  /** GI mode: around each cascade's draw, top cascade (`count − 1`) first (per-cascade timers). */
  gicascade: { cascade: number; count: number; phase: 'begin' | 'end' };
  /** A frame was submitted; `stats` is the renderer's live stats object. */
  render: { stats: SdfFrameStats };
}

/**
 * Every built-in light type, the default of `options.lights` (one light shader handles any mix).
 * Add user types after them: `lights: [...builtinLightTypes, myLightDescriptor]`.
 */
export const builtinLightTypes: readonly LightDescriptor[] = [
  circleLightDescriptor,
  flashlightDescriptor,
  spotLightDescriptor,
  directionalLightDescriptor,
  lineLightDescriptor,
];

const size = new Vector2();

/**
 * Renders 2D signed-distance-field scenes with soft shadows through a user's WebGLRenderer:
 * a tiled distance pass into a memoised field, then a full-screen lighting pass.
 *
 * @example
 * ```ts
 * const sdf = new SdfRenderer(renderer);
 * sdf.setViewArea(new Vector2(0, 0), new Vector2(1600, 900));
 * sdf.add(new Circle(new Vector2(800, 450), 100), new CircleLight(new Vector2(300, 600), 0xffaa66, 200));
 * await sdf.compile();
 * sdf.render();
 * ```
 */
export class SdfRenderer extends EventDispatcher<SdfRendererEventMap> {
  /** Live settings; change them directly or through {@link setSettings}. */
  readonly settings: SdfSettings;
  /** Numbers of the last frame (same object every frame). */
  readonly stats: SdfFrameStats = emptyStats();
  /** The world↔display mapping. */
  readonly view = new ViewTransform();
  readonly shapes = new Set<Shape>();
  readonly lights = new Set<Light>();
  private pixelRatio: number;
  private field!: FieldTarget;
  private distance!: DistancePass;
  private planner!: DistancePlanner;
  private lighting!: LightsPass;
  private palette!: DataTexture;
  private noise: DataTexture | null = null;
  private readonly lightTypes: readonly LightDescriptor[];
  private readonly paletteSize: number;
  private readonly extraTypes: ShapeDescriptor[];
  private disposed = false;
  private readonly fieldSize = new Vector2();
  /** Some visible shape had a relief / a finite height in the last distance pass. */
  private readonly planFlags = { relief: false, heights: false };
  /** How the field and light sums are stored (resolved from the `fieldEncoding` option). */
  readonly fieldEncoding: FieldEncoding;
  /** GI mode (built per mode; see `settings.globalIllumination`). */
  private readonly gi: GiState;

  constructor(
    readonly renderer: WebGLRenderer,
    options: SdfRendererOptions = {},
  ) {
    super();
    this.settings = { ...defaultSettings(), ...options.settings };
    this.lightTypes = options.lights ?? builtinLightTypes;
    this.paletteSize = options.paletteSize ?? 256;
    this.extraTypes = options.shapes ?? [];
    this.fieldEncoding = resolveFieldEncoding(options.fieldEncoding, renderer);
    this.gi = new GiState(this.fieldEncoding === 'float');
    this.gi.needsRebuild(this.settings.globalIllumination);
    renderer.getSize(size);
    this.pixelRatio = options.pixelRatio ?? renderer.getPixelRatio();
    this.view.displaySize.set(options.width ?? size.x, options.height ?? size.y);
    this.view.size.copy(this.view.displaySize);
    this.build();
  }

  /** Creates every GPU-side object (also after a context restore, see {@link rebuild}). */
  private build(): void {
    const maxUniforms = this.renderer.capabilities.maxFragmentUniforms;
    const byte = this.fieldEncoding === 'byte';
    this.field = new FieldTarget(byte, this.gi.built);
    this.distance = new DistancePass(maxUniforms, byte, this.gi.built);
    this.gi.create((cascade, count, phase) =>
      this.dispatchEvent({ type: 'gicascade', cascade, count, phase }),
    );
    this.planner = new DistancePlanner(this.distance.programs);
    this.lighting = new LightsPass(this.lightTypes, byte);
    this.lighting.setShadowTrace(this.settings.shadowTraceCount, this.settings.secondShadows);
    this.palette = createPaletteTexture(this.paletteSize);
    this.distance.programs.frame.setPalette(this.palette, this.paletteSize);
    for (const t of this.extraTypes) this.distance.programs.register(t);
    for (const s of this.shapes) this.distance.programs.register(s.descriptor as ShapeDescriptor);
  }

  /** Shallow-merges settings (colours and textures are replaced by reference). */
  setSettings(partial: Partial<SdfSettings>): void {
    Object.assign(this.settings, partial);
  }

  /** Sets the world rectangle shown: `bottomLeft` (y-up world) and its `size`. */
  setViewArea(bottomLeft: Vector2, viewSize: Vector2): void {
    this.view.bottomLeft.copy(bottomLeft);
    this.view.size.copy(viewSize);
  }

  /** CSS size of the output and the device pixel ratio (used when `enableHighDpiRendering`). */
  setSize(width: number, height: number, pixelRatio = this.pixelRatio): void {
    this.view.displaySize.set(Math.max(1, width), Math.max(1, height));
    this.pixelRatio = pixelRatio;
  }

  /** Display (CSS px, origin top-left) → world. */
  displayToWorld(display: Vector2, target = new Vector2()): Vector2 {
    return this.view.displayToWorld(display, target);
  }

  /** World → display (CSS px, origin top-left). */
  worldToDisplay(world: Vector2, target = new Vector2()): Vector2 {
    return this.view.worldToDisplay(world, target);
  }

  add(...drawables: Drawable[]): this {
    for (const d of drawables) {
      if (d instanceof Light) this.lights.add(d);
      else {
        this.shapes.add(d);
        this.distance.programs.register(d.descriptor as ShapeDescriptor);
      }
    }
    return this;
  }

  remove(...drawables: Drawable[]): this {
    for (const d of drawables) {
      if (d instanceof Light) this.lights.delete(d);
      else this.shapes.delete(d);
    }
    return this;
  }

  clear(): this {
    this.shapes.clear();
    this.lights.clear();
    return this;
  }

  /** Compiles every queued shader variant and the lighting shader in parallel; resolves when ready. */
  async compile(): Promise<void> {
    const lights = this.lighting.compile(this.renderer);
    const gi = this.gi.compile(this.renderer);
    await Promise.all([this.distance.compile(this.renderer, this.field), lights, gi]);
    this.dispatchEvent({ type: 'compiled' });
  }

  /** Whether GI can run here (it needs float render targets); see `settings.globalIllumination`. */
  get giAvailable(): boolean {
    return this.gi.available;
  }

  /** Frees every GPU resource and creates it again (after `webglcontextrestored`). */
  rebuild(): void {
    this.disposeGpu();
    this.build();
  }

  /** Frees every GPU resource; the renderer is unusable afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.disposeGpu();
  }

  private disposeGpu(): void {
    this.field.dispose();
    this.distance.dispose();
    this.lighting.dispose();
    this.gi.dispose();
    this.palette.dispose();
    this.noise?.dispose();
    this.noise = null;
  }

  /**
   * Draws the scene into `target` (null: the canvas, honouring the renderer's viewport).
   * Renderer state (render target, autoClear) is restored afterwards.
   */
  render(target: WebGLRenderTarget | null = null): void {
    if (this.disposed) throw new Error('three-sdf2d: render() after dispose()');
    const start = performance.now();
    const r = this.renderer;
    const s = this.settings;
    const stats = this.stats;
    // GI on/off changes what the distance programs write: rebuild them for the new mode.
    if (this.gi.needsRebuild(s.globalIllumination)) this.rebuild();
    this.dispatchEvent({ type: 'beforerender' });
    const previousTarget = r.getRenderTarget();
    const previousAutoClear = r.autoClear;
    r.autoClear = false;

    if (target) size.set(target.width, target.height);
    else r.getDrawingBufferSize(size);
    const outW = size.x;
    const outH = size.y;
    const logicalW = this.view.displaySize.x * (s.enableHighDpiRendering ? this.pixelRatio : 1);
    const toOutput = Math.min(1, logicalW / outW);
    const clampScale = (v: number) => Math.min(1, Math.max(0.05, v));
    const dScale = toOutput * clampScale(s.distanceScale);
    const lScale = toOutput * clampScale(s.lightsScale);
    this.field.resize(outW * dScale, outH * dScale);

    this.drawDistance();
    this.dispatchEvent({ type: 'afterdistance' });

    const l = this.lighting;
    l.render(
      r,
      {
        field: this.fieldTextures(),
        lights: this.lights,
        view: this.view,
        settings: s,
        outputWidth: outW,
        outputHeight: outH,
        scale: lScale,
        // Like three's own materials: encode for the canvas only. A render target holds linear
        // values (an sRGB8 one is encoded by the GPU on write).
        encodeSrgb: !target && r.outputColorSpace === SRGBColorSpace,
        emission: this.field.emission,
        globalIllumination: this.gi.pass ? (sums) => this.renderGi(sums, outW) : undefined,
      },
      target,
    );
    const lit = l.lights;
    stats.lightsDrawn = lit.drawn;
    stats.lightsCulled = lit.culled;
    stats.lightTiles = lit.tiling.leaves;
    stats.maxLightsPerTile = lit.tiling.maxPerTile;
    stats.averageLightsPerTile = lit.tiling.averagePerTile;
    stats.lightProgramTypes = l.programTypes;
    stats.lightsWidth = l.shadingSize.x;
    stats.lightsHeight = l.shadingSize.y;
    this.gi.report(stats);

    r.setRenderTarget(previousTarget);
    r.autoClear = previousAutoClear;
    stats.drawCalls = this.distance.draws + l.draws + (this.gi.pass?.draws ?? 0);
    stats.cpuMs = performance.now() - start;
    this.dispatchEvent({ type: 'render', stats });
  }

  /** The memoised field as the lighting and GI passes read it. */
  private fieldTextures(): FieldTextures {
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
      viewSize: this.view.size,
      clampDistance: this.distance.programs.frame.clamp,
      inverted: this.settings.isWorldInverted,
    };
  }

  /** Runs the cascades between the light sums and the shading (GI mode). */
  private renderGi(sums: LightSums, outputWidth: number): GiLight | null {
    const pass = this.gi.pass;
    const emission = this.field.emission;
    if (!pass || !emission) return null;
    const s = this.settings;
    return pass.render(
      this.renderer,
      { field: this.fieldTextures(), emission, lightSums: sums, outputWidth, settings: s },
      s.giIntensity,
    );
  }

  private textureFor(name: string) {
    const given = this.settings.textures[name];
    if (given) return given;
    this.noise ??= createValueNoiseTexture();
    return this.noise;
  }

  /** Plans the visible shapes into tiles and draws the field. */
  private drawDistance(): void {
    const frame = this.distance.programs.frame;
    updatePalette(this.palette, this.settings.palette);
    for (const name of frame.textureNames()) frame.setTexture(name, this.textureFor(name));
    const emitters = this.gi.emitters;
    emitters?.begin();
    const plan = this.planner.plan(this.shapes, this.view, this.settings, this.field.used.x, emitters);
    if (emitters) {
      emitters.end();
      frame.u_emitters.value = emitters.texture;
    }
    this.distance.render(this.renderer, plan, this.field);
    this.planFlags.relief = plan.relief;
    this.planFlags.heights = plan.heights;
    const stats = Object.assign(this.stats, plan.stats);
    stats.chunkedTiles = this.distance.chunkedTiles;
    stats.distanceWidth = this.field.used.x;
    stats.distanceHeight = this.field.used.y;
    const programs = this.distance.programs;
    stats.variantsPending = programs.pendingCount;
    stats.variantsReady = programs.variants.size - stats.variantsPending;
    if (programs.hasQueued) {
      // Variants first needed this frame compile in the background (tiles used ready ones).
      this.distance.compile(this.renderer, this.field).then(
        () => this.dispatchEvent({ type: 'compiled' }),
        // A lost context rejects pending compiles; rebuild() recompiles everything.
        () => undefined,
      );
    }
  }
}
