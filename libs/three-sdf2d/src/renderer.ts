import {
  type DataTexture,
  EventDispatcher,
  SRGBColorSpace,
  Vector2,
  Vector4,
  type WebGLRenderer,
  type WebGLRenderTarget,
} from 'three';
import { ViewTransform } from './coordinates.js';
import type { ShapeDescriptor } from './drawables/descriptor.js';
import type { Shape } from './drawables/shape.js';
import type { LightDescriptor } from './lights/descriptor.js';
import { Light } from './lights/descriptor.js';
import { circleLightDescriptor, flashlightDescriptor } from './lights/lights.js';
import { packProperties, packShapeColor } from './pack.js';
import { DistancePass, type Variant } from './passes/distance-pass.js';
import { LightsPass } from './passes/lights-pass.js';
import {
  defaultSettings,
  emptyStats,
  type FieldEncoding,
  type SdfFrameStats,
  type SdfRendererOptions,
  type SdfSettings,
} from './settings.js';
import { createPaletteTexture, createValueNoiseTexture, updatePalette } from './textures.js';
import { gridTiles } from './tiles/binning.js';
import { type PlannedTile, planTile } from './tiles/plan.js';
import { chooseVariant, chunkLists, idealVariant, singleTypeVariants } from './tiles/variants.js';

const powerOfTwoAbove = (n: number) => (n <= 0 ? 0 : 2 ** Math.ceil(Math.log2(n)));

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
  /** A frame was submitted; `stats` is the renderer's live stats object. */
  render: { stats: SdfFrameStats };
}

const ndc = new Vector4();
const solidColor = new Float32Array([1, 1, 1, 1]);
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
  private distance!: DistancePass;
  private lighting!: LightsPass;
  private palette!: DataTexture;
  private noise: DataTexture | null = null;
  private packed: Float32Array[] = [];
  private byType: Shape[][] = [];
  private readonly lightTypes: readonly LightDescriptor[];
  private readonly paletteSize: number;
  private readonly extraTypes: ShapeDescriptor[];
  private disposed = false;
  private readonly fieldSize = new Vector2();
  /** How the field and light sums are stored (resolved from the `fieldEncoding` option). */
  readonly fieldEncoding: FieldEncoding;

  constructor(
    readonly renderer: WebGLRenderer,
    options: SdfRendererOptions = {},
  ) {
    super();
    this.settings = { ...defaultSettings(), ...options.settings };
    this.lightTypes = options.lights ?? [circleLightDescriptor, flashlightDescriptor];
    this.paletteSize = options.paletteSize ?? 256;
    this.extraTypes = options.shapes ?? [];
    const encoding = options.fieldEncoding ?? 'auto';
    if (encoding !== 'auto' && encoding !== 'float' && encoding !== 'byte')
      throw new Error(
        `three-sdf2d: fieldEncoding must be 'auto', 'float' or 'byte', not ${String(encoding)}`,
      );
    const floatTargets = renderer.extensions.has('EXT_color_buffer_float');
    if (encoding === 'float' && !floatTargets)
      throw new Error(
        "three-sdf2d: fieldEncoding 'float' needs EXT_color_buffer_float; use 'auto' or 'byte'",
      );
    this.fieldEncoding = encoding === 'auto' ? (floatTargets ? 'float' : 'byte') : encoding;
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
    this.distance = new DistancePass(maxUniforms, byte);
    this.lighting = new LightsPass(this.lightTypes, byte);
    this.lighting.setShadowTrace(this.settings.shadowTraceCount, this.settings.secondShadows);
    this.palette = createPaletteTexture(this.paletteSize);
    this.distance.shared.u_palette.value = this.palette;
    this.distance.shared.u_paletteSize.value = this.paletteSize;
    this.packed = [];
    this.byType = [];
    for (const t of this.extraTypes) this.registerType(t);
    for (const s of this.shapes) this.registerType(s.descriptor as ShapeDescriptor);
  }

  private registerType(type: ShapeDescriptor): number {
    const before = this.distance.types.length;
    const index = this.distance.register(type);
    if (this.distance.types.length > before) {
      this.packed.push(new Float32Array(0));
      this.byType.push([]);
      const steps = this.distance.types.map((t) => this.distance.stepsOf(t));
      for (const v of singleTypeVariants(steps)) if (v[index]! > 0) this.distance.variant(v);
      this.distance.variant(steps.map(() => 0));
    }
    return index;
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
        this.registerType(d.descriptor as ShapeDescriptor);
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
    const previous = this.renderer.getRenderTarget();
    const scene = this.lighting.compileScene();
    this.renderer.setRenderTarget(null);
    const lights = this.renderer.compileAsync(scene, this.lighting.camera);
    this.renderer.setRenderTarget(previous);
    await Promise.all([this.distance.compilePending(this.renderer), lights]);
    this.dispatchEvent({ type: 'compiled' });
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
    this.distance.dispose();
    this.lighting.dispose();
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
    this.distance.resize(outW * dScale, outH * dScale);

    this.drawDistance();
    this.dispatchEvent({ type: 'afterdistance' });

    const l = this.lighting;
    const dt = this.distance.target;
    this.fieldSize.set(dt.width, dt.height);
    l.render(
      r,
      {
        field: {
          color: dt.textures[0]!,
          distance: dt.textures[1]!,
          used: this.distance.used,
          size: this.fieldSize,
          decodeScale: this.distance.decodeScale,
          viewSize: this.view.size,
          inverted: s.isWorldInverted,
        },
        lights: this.lights,
        view: this.view,
        settings: s,
        outputWidth: outW,
        outputHeight: outH,
        scale: lScale,
        // Like three's own materials: encode for the canvas only. A render target holds linear
        // values (an sRGB8 one is encoded by the GPU on write).
        encodeSrgb: !target && r.outputColorSpace === SRGBColorSpace,
      },
      target,
    );
    const lit = l.lights;
    stats.lightsDrawn = lit.drawn;
    stats.lightsCulled = lit.culled;
    stats.lightTiles = lit.tiling.leaves;
    stats.maxLightsPerTile = lit.tiling.maxPerTile;
    stats.averageLightsPerTile = lit.tiling.averagePerTile;
    stats.lightsWidth = l.shadingSize.x;
    stats.lightsHeight = l.shadingSize.y;

    r.setRenderTarget(previousTarget);
    r.autoClear = previousAutoClear;
    stats.drawCalls = this.distance.draws + l.draws;
    stats.distanceWidth = this.distance.used.x;
    stats.distanceHeight = this.distance.used.y;
    stats.variantsPending = this.distance.pendingCount;
    stats.variantsReady = this.distance.variants.size - stats.variantsPending;
    if (this.distance.hasQueued) {
      this.distance.compilePending(r).then(
        () => this.dispatchEvent({ type: 'compiled' }),
        // A lost context rejects pending compiles; rebuild() recompiles everything.
        () => undefined,
      );
    }
    stats.cpuMs = performance.now() - start;
    this.dispatchEvent({ type: 'render', stats });
  }

  private textureFor(name: string) {
    const given = this.settings.textures[name];
    if (given) return given;
    this.noise ??= createValueNoiseTexture();
    return this.noise;
  }

  /** Packs shapes per type in view space, plans tiles and draws them. */
  private drawDistance(): void {
    const s = this.settings;
    const v = this.view;
    const pass = this.distance;
    const types = pass.types;
    for (const list of this.byType) list.length = 0;
    for (const shape of this.shapes) {
      if (!shape.visible) continue;
      this.byType[this.registerType(shape.descriptor as ShapeDescriptor)]!.push(shape);
    }
    let hasInverted = false;
    // Wall colour of solid tiles: the first inverted shape's, else the first shape's.
    let wall: Shape | undefined;
    types.forEach((type, t) => {
      const list = this.byType[t]!;
      const stride = type.slots * 4;
      if (this.packed[t]!.length < list.length * stride) {
        this.packed[t] = new Float32Array(Math.max(list.length, 16) * stride * 2);
      }
      const out = this.packed[t]!;
      for (let i = 0; i < list.length; i++) {
        packShapeColor(list[i]!, out, i * stride);
        packProperties(type.layout, list[i]!, v, out, i * stride);
      }
      if (list.length === 0) return;
      if (type.combine === 'inverted' && !hasInverted) {
        hasInverted = true;
        wall = list[0];
      }
      wall ??= list[0];
    });
    if (wall) packShapeColor(wall, solidColor, 0);
    pass.setSolidColor(solidColor);

    const diagonal = Math.hypot(v.size.x, v.size.y);
    const clamp = s.fieldClampDistance > 0 ? s.fieldClampDistance : diagonal / 16;
    pass.shared.u_clamp.value = clamp;
    pass.shared.u_fieldScale.value = 1024 / v.size.x;
    v.center(pass.shared.u_viewCenter.value);
    pass.shared.u_viewSize.value.copy(v.size);
    updatePalette(this.palette, s.palette);
    for (const [name, uniform] of pass.textureUniforms) uniform.value = this.textureFor(name);

    const steps = types.map((t) => pass.stepsOf(t));
    const area = {
      x0: v.bottomLeft.x,
      y0: v.bottomLeft.y,
      x1: v.bottomLeft.x + v.size.x,
      y1: v.bottomLeft.y + v.size.y,
    };
    const n = Math.max(1, Math.round(s.tileMultiplier));
    const leaves: PlannedTile[] = [];
    const inverted = types.map((t) => t.combine === 'inverted');
    const input = {
      objects: this.byType,
      clamp,
      inverted,
      steps,
      maxSplits: Math.max(0, Math.round(s.maxTileSplits)),
      minTileSize: (v.size.x / Math.max(1, pass.used.x)) * 8,
      splitAbove: s.tileSplitThreshold,
    };
    for (const tile of gridTiles(area, n, n)) planTile(tile, input, leaves);

    const stats = this.stats;
    stats.shapes = this.byType.reduce((a, l) => a + l.length, 0);
    stats.tiles = n * n;
    stats.tilesDrawn = leaves.length;
    stats.splitTiles = 0;
    stats.chunkedTiles = 0;
    stats.maxObjectsPerTile = 0;
    let total = 0;
    const ready = [...pass.variants.values()].filter((x) => x.ready).map((x) => x.counts);
    const slots = types.map((t) => t.slots);
    const maxReady = types.map((_, t) => {
      let m = 0;
      for (const c of ready) if (c.every((k, i) => i === t || k === 0)) m = Math.max(m, c[t] ?? 0);
      return m > 0 ? m : Math.max(...steps[t]!);
    });

    // Chunks are combined by min, which a smooth union is not: a smooth type is never cut while
    // the uniform budget holds all of a tile's objects (one larger variant, compiled on demand).
    const budgetCounts = types.map((type) => 2 ** Math.floor(Math.log2(pass.uniformBudget / type.slots)));
    const chunkSizes = types.map((type, t) =>
      typeof type.combine === 'object' ? Math.max(maxReady[t]!, budgetCounts[t]!) : maxReady[t]!,
    );
    pass.begin(this.renderer);
    for (const leaf of leaves) {
      if (leaf.depth > 0) stats.splitTiles++;
      const count = leaf.counts.reduce((a, b) => a + b, 0);
      total += count;
      stats.maxObjectsPerTile = Math.max(stats.maxObjectsPerTile, count);
      const t = leaf.tile;
      const hx = 0.5 * v.size.x;
      const hy = 0.5 * v.size.y;
      const cx = v.bottomLeft.x + hx;
      const cy = v.bottomLeft.y + hy;
      ndc.set((t.x0 - cx) / hx, (t.y0 - cy) / hy, (t.x1 - cx) / hx, (t.y1 - cy) / hy);
      const solid = hasInverted && leaf.counts.every((c, i) => !inverted[i] || c === 0);
      let variant: Variant | undefined;
      if (leaf.ideal) {
        variant = pass.variant(leaf.ideal);
        if (!variant.ready) {
          const alternative = chooseVariant(leaf.counts, ready, slots);
          variant = alternative
            ? pass.variant(alternative)
            : maxReady.every((m) => m > 0)
              ? undefined
              : variant;
        }
      }
      if (variant) {
        pass.drawTile(this.renderer, variant, ndc, leaf.lists, this.packed, solid);
        continue;
      }
      stats.chunkedTiles++;
      const draws = chunkLists(leaf.lists, chunkSizes, inverted);
      draws.forEach((lists, i) => {
        const counts = lists.map((l) => l.length);
        if (i === 0 && draws.length > 1 && !solid && counts.every((c) => c === 0)) return;
        // Odd counts round up to a power of two, within the budget, so few extra variants exist.
        const rounded = counts.map((c, t) => Math.max(c, Math.min(powerOfTwoAbove(c), budgetCounts[t]!)));
        const chunkVariant = pass.variant(idealVariant(counts, steps) ?? rounded);
        pass.drawTile(this.renderer, chunkVariant, ndc, lists, this.packed, solid && i === 0);
      });
    }
    stats.averageObjectsPerTile = leaves.length > 0 ? total / leaves.length : 0;
  }
}
