import { EventDispatcher, SRGBColorSpace, Vector2, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import { type PipelineBackend, webglBackend } from './backend.js';
import { ViewTransform } from './coordinates.js';
import type { ShapeDescriptor } from './drawables/descriptor.js';
import type { Shape } from './drawables/shape.js';
import { GiState } from './gi/gi-state.js';
import { builtinLightTypes } from './lights/builtin.js';
import type { LightDescriptor } from './lights/descriptor.js';
import { Light } from './lights/descriptor.js';
import { resolveFieldEncoding } from './passes/field-target.js';
import { lightingSize } from './passes/shading-pass.js';
import { buildPipeline, type Pipeline, reportStages, StageInputs } from './pipeline.js';
import type { Drawable, SdfRendererEventMap } from './renderer-events.js';
import {
  defaultSettings,
  emptyStats,
  type FieldEncoding,
  type SdfFrameStats,
  type SdfRendererOptions,
  type SdfSettings,
} from './settings.js';

export type { Drawable, SdfRendererEventMap };

const size = new Vector2();

/**
 * Renders 2D signed-distance-field scenes with soft shadows through a user's WebGLRenderer, as
 * one pipeline of stages: field → light sums → (GI) → shading, each stage's output record
 * feeding the next (see backend.ts for the stage contract and the backend seam).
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
  private pipeline!: Pipeline;
  /** Makes the stages (the seam a second backend plugs into). */
  private readonly backend: PipelineBackend = webglBackend;
  private readonly lightTypes: readonly LightDescriptor[];
  private readonly paletteSize: number;
  private readonly extraTypes: ShapeDescriptor[];
  private disposed = false;
  /** How the field and light sums are stored (resolved from the `fieldEncoding` option). */
  readonly fieldEncoding: FieldEncoding;
  /** GI mode (built per mode; see `settings.globalIllumination`). */
  private readonly gi: GiState;
  /** Each stage's input record, refilled every frame (no per-frame allocation). */
  private readonly inputs: StageInputs;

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
    this.inputs = new StageInputs(
      this.shapes,
      this.lights,
      this.view,
      this.settings,
      this.stats,
      this.pipeline,
    );
  }

  /** Creates every GPU-side object (also after a context restore, see {@link rebuild}). */
  private build(): void {
    this.gi.create();
    this.pipeline = buildPipeline(this.backend, {
      maxUniforms: this.renderer.capabilities.maxFragmentUniforms,
      byteField: this.fieldEncoding === 'byte',
      gi: this.gi.built,
      paletteSize: this.paletteSize,
      shapeTypes: [...this.extraTypes, ...[...this.shapes].map((s) => s.descriptor as ShapeDescriptor)],
      lightTypes: this.lightTypes,
      settings: this.settings,
      onCompiled: () => this.dispatchEvent({ type: 'compiled' }),
      onCascade: (cascade, count, phase) => this.dispatchEvent({ type: 'gicascade', cascade, count, phase }),
    });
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
        this.pipeline.field.register(d.descriptor as ShapeDescriptor);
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
    const r = this.renderer;
    const p = this.pipeline;
    await Promise.all([p.field.compile(r), p.lightSums.compile(r), p.gi?.compile(r), p.shading.compile(r)]);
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
    const p = this.pipeline;
    p.field.dispose();
    p.lightSums.dispose();
    p.gi?.dispose();
    p.shading.dispose();
    this.gi.dispose();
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
    const p = this.pipeline;
    const view = this.view;

    const { field: fieldIn, sums: sumsIn, gi: giIn, shading: shadingIn } = this.inputs;
    fieldIn.shapes = this.shapes;
    fieldIn.view = view;
    fieldIn.settings = s;
    fieldIn.width = outW * dScale;
    fieldIn.height = outH * dScale;
    fieldIn.emitters = this.gi.emitters;
    fieldIn.stats = stats;
    p.field.render(r, fieldIn, p.fieldOut);
    this.dispatchEvent({ type: 'afterdistance' });

    const [lightW, lightH] = lightingSize(outW, outH, lScale);
    sumsIn.field = p.fieldOut;
    sumsIn.lights = this.lights;
    sumsIn.view = view;
    sumsIn.settings = s;
    sumsIn.width = lightW;
    sumsIn.height = lightH;
    p.lightSums.render(r, sumsIn, p.sumsOut);

    if (p.gi && p.giOut) {
      giIn.field = p.fieldOut;
      giIn.lightSums = p.sumsOut;
      giIn.outputWidth = outW;
      giIn.viewOrigin = view.bottomLeft;
      giIn.settings = s;
      p.gi.render(r, giIn, p.giOut);
    }

    shadingIn.field = p.fieldOut;
    shadingIn.lightSums = p.sumsOut;
    shadingIn.gi = p.giOut;
    shadingIn.settings = s;
    shadingIn.viewWidth = view.size.x;
    shadingIn.outputWidth = outW;
    shadingIn.outputHeight = outH;
    shadingIn.scale = lScale;
    // Like three's own materials: encode for the canvas only. A render target holds linear
    // values (an sRGB8 one is encoded by the GPU on write).
    shadingIn.encodeSrgb = !target && r.outputColorSpace === SRGBColorSpace;
    p.shading.render(r, shadingIn, target);

    reportStages(p, stats);
    this.gi.report(stats, p.gi?.layout ?? null);

    r.setRenderTarget(previousTarget);
    r.autoClear = previousAutoClear;
    stats.cpuMs = performance.now() - start;
    this.dispatchEvent({ type: 'render', stats });
  }
}
