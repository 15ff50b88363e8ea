import { Color, type Texture } from 'three';
import type { ShapeDescriptor } from './drawables/descriptor.js';
import type { LightDescriptor } from './lights/descriptor.js';

/** Settings that may change every frame (cheap ones) or occasionally (marked "recompiles"). */
export interface SdfSettings {
  /** Render at the device pixel ratio given to `setSize`. @defaultValue false */
  enableHighDpiRendering: boolean;
  /** The view is cut into `tileMultiplier × tileMultiplier` tiles; 1 = a single tile. @defaultValue 8 */
  tileMultiplier: number;
  /** Swap solid and empty: objects become holes in a solid world. @defaultValue false */
  isWorldInverted: boolean;
  /** Lights farther than this from the view (world units) are culled; they fade out before it. @defaultValue 400 */
  lightCutoffDistance: number;
  /** Resolution of the distance field relative to the output (0.05–1). Cheap to change. @defaultValue 0.5 */
  distanceScale: number;
  /** Resolution of the lighting pass relative to the output (0.05–1). Cheap to change. @defaultValue 1 */
  lightsScale: number;
  /** Linear RGB ambient light. @defaultValue (0.25, 0.15, 0.25) */
  ambientLight: Color;
  /** Linear RGB background (lit like the floor). @defaultValue white */
  backgroundColor: Color;
  /** Background alpha; below 1 the SDF image blends over what is already in the target. @defaultValue 1 */
  backgroundOpacity: number;
  /** Palette entries (linear RGB); uploaded to a texture when it changes, so editing per frame is fine. */
  palette: Color[];
  /** Named textures sampled by shapes (`noiseTexture` for NoisyPolygon / InvertedTunnel). */
  textures: Record<string, Texture>;
  /**
   * Resolution of the shadow traces relative to the lighting pass (0.1–1). Soft shadows survive
   * half resolution well and the traces are most of a frame's cost. @defaultValue 0.5
   */
  shadowScale: number;
  /**
   * Hemisphere ambient inside objects instead of `ambientLight`: `sky` where the shape's outward
   * normal (the field's gradient) points up, `ground` where it points down, mixed between. Lights
   * shapes from above like a sky does. `null`: off (sdf-2d's flat ambient). @defaultValue null
   */
  hemisphereLight: { sky: Color; ground: Color } | null;
  /** Light fraction reaching the inside of objects. @defaultValue 0.75 */
  lightPenetrationRatio: number;
  /** Sphere-trace steps per light (8–32); recompiles the lighting shader. @defaultValue 16 */
  shadowTraceCount: number;
  /**
   * sdf-2d's soft shadows stop at the first occluder, so an object standing in another's shadow
   * casts a second, darker shadow inside it. `false`: rays cross occluders and the one nearest the
   * light decides, so shadowed objects cast no shadow of their own; occluded rays get up to twice
   * `shadowTraceCount` steps (the thesis scene takes ~1.4× as long a frame). Recompiles the light shader.
   * @defaultValue true
   */
  secondShadows: boolean;
  /** Interleaved-gradient-noise dithering of the output, removes banding. @defaultValue true */
  dithering: boolean;
  /**
   * The memoised field is clamped to ±this (world units); objects farther than it from a tile are
   * not uploaded to it. Larger is softer/longer shadow traces but more objects per tile.
   * `0` = automatic: 1/16 of the view diagonal (sdf-2d's half tile diagonal at 8×8 tiles).
   * @defaultValue 0
   */
  fieldClampDistance: number;
  /** Maximum quad-tree splits of a crowded or over-full tile (then it is drawn in chunks). @defaultValue 3 */
  maxTileSplits: number;
  /**
   * Tiles with more objects than this are split (adaptive tiles, up to `maxTileSplits`). 8 (with 3
   * splits) draws the thesis scene's field in 0.39× the time of 16 (with 2): e2e/README.md.
   * @defaultValue 8
   */
  tileSplitThreshold: number;
  /**
   * Per-tile light lists: each tile of the light pass (the `tileMultiplier` grid, split where
   * crowded) evaluates only the lights whose reach meets it. `false` evaluates every drawn light
   * at every pixel (same image; a reference for tests and comparisons). @defaultValue true
   */
  lightBinning: boolean;
  /** Light tiles reached by more lights than this are split in four (up to `maxLightTileSplits`). @defaultValue 16 */
  lightTileSplitThreshold: number;
  /** Maximum quad-tree splits of a crowded light tile; no light is ever dropped. @defaultValue 3 */
  maxLightTileSplits: number;
  /**
   * Global illumination with radiance cascades over the memoised field: emissive shapes
   * (`emission`) light the scene with soft shadows, bounce light and colour bleeding; the
   * direct lights still add their own light on top. Needs float render targets (otherwise the
   * renderer warns once, reports `giAvailable = false` and `stats.giCascades = 0` and draws direct light only).
   * Turning it on or off rebuilds the distance programs once. @defaultValue false
   */
  globalIllumination: boolean;
  /**
   * Cascade-0 probe spacing in output pixels; cost falls with its square, sharpness of GI shadows
   * with it (the autoscaler's GI lever). 6 keeps a 1920×1080 GI frame near 2× the direct path's
   * on a software renderer; 2–4 for sharper GI shadows where the GPU allows. @defaultValue 6
   */
  giProbeSpacing: number;
  /** Share of last frame's GI light that lit surfaces reflect back (one bounce per frame, 0–1). @defaultValue 0.5 */
  giBounce: number;
  /** Share of the direct lights' light that lit surfaces reflect into the cascades (0: lights add no GI). @defaultValue 1 */
  giLightInjection: number;
  /** Multiplier of the GI light in the shading. @defaultValue 1 */
  giIntensity: number;
  /**
   * Merge each ray with the four upper probes through rays of their own instead of one bilinear
   * fetch: no ringing around small emitters, about 4× the ray cost. @defaultValue false
   */
  giBilinearFix: boolean;
  /** Sphere-trace steps per cascade ray (4–64); recompiles the cascade shader. @defaultValue 16 */
  giSteps: number;
  /**
   * Temporal accumulation of the GI light: the share of last frame's light kept per probe (0 off,
   * up to 0.95). It damps small frame-to-frame changes (shimmer of a slowly moving emitter, a faint
   * blink); a probe whose light changed by more than a quarter takes the new light at once, so a
   * moved emitter leaves no trail. The history is dropped when the view moves or is resized, and
   * after a context loss. @defaultValue 0
   */
  giTemporal: number;
}

/** Storage of the memoised field and light sums: half float, or companded 8-bit. */
export type FieldEncoding = 'float' | 'byte';

/** Constructor options of {@link SdfRenderer}. */
export interface SdfRendererOptions {
  /** Shape types to compile up front (built-ins are registered on first use too). */
  shapes?: ShapeDescriptor[];
  /** Light types to support; default every built-in one. Fixed after construction. */
  lights?: readonly LightDescriptor[];
  /** Palette texture width. @defaultValue 256 */
  paletteSize?: number;
  /** Initial settings. */
  settings?: Partial<SdfSettings>;
  /**
   * How the memoised field and the light sums are stored. `'float'`: half-float targets (needs
   * EXT_color_buffer_float). `'byte'`: 8-bit targets holding companded values (precision is
   * finest at object edges and in dim light) for devices without float render targets. @defaultValue `'auto'`: float when the extension exists, else byte
   */
  fieldEncoding?: 'auto' | FieldEncoding;
  /** CSS size of the output; default the renderer's drawing-buffer size ÷ pixel ratio. */
  width?: number;
  height?: number;
  pixelRatio?: number;
}

/** Per-frame numbers, a plain object refreshed by every `render()` (read it, do not keep it). */
export interface SdfFrameStats {
  /** Visible shapes submitted. */
  shapes: number;
  /** Visible lights drawn, and those culled (beyond `lightCutoffDistance`, or whose reach misses the view). */
  lightsDrawn: number;
  lightsCulled: number;
  /** Tiles of the grid, and leaf tiles after splitting. */
  tiles: number;
  tilesDrawn: number;
  splitTiles: number;
  /** Tiles that had to be drawn in several depth-combined chunks. */
  chunkedTiles: number;
  /** Mean and max objects uploaded per leaf tile. */
  averageObjectsPerTile: number;
  maxObjectsPerTile: number;
  /** Leaf tiles of the light pass, and the longest / mean light list among them. */
  lightTiles: number;
  maxLightsPerTile: number;
  averageLightsPerTile: number;
  /**
   * Light types the light program of this frame handles: all of them, or only those the frame's
   * lights use once that program variant has compiled (in the background).
   */
  lightProgramTypes: number;
  /** Draw calls of this frame (one per distance variant in use + lighting + blits). */
  drawCalls: number;
  /**
   * Bytes of scene data this frame sent to the GPU (the distance pass's object texture rows and
   * tile instances that changed since the last frame; 0 for a static scene).
   */
  uploadedBytes: number;
  /** Compiled / still compiling distance variants. */
  variantsReady: number;
  variantsPending: number;
  /** Effective resolutions in pixels. */
  distanceWidth: number;
  distanceHeight: number;
  lightsWidth: number;
  lightsHeight: number;
  /** Cascades and cascade-0 probe grid of the frame's GI; 0 when GI did not run (off, or no float targets). */
  giCascades: number;
  giProbesX: number;
  giProbesY: number;
  /** CPU time spent in render(), ms. */
  cpuMs: number;
}

/** The defaults (sdf-2d's, plus the new ones). */
export function defaultSettings(): SdfSettings {
  return {
    enableHighDpiRendering: false,
    tileMultiplier: 8,
    isWorldInverted: false,
    lightCutoffDistance: 400,
    distanceScale: 0.5,
    lightsScale: 1,
    ambientLight: new Color(0.25, 0.15, 0.25),
    backgroundColor: new Color(1, 1, 1),
    backgroundOpacity: 1,
    palette: [],
    textures: {},
    shadowScale: 0.5,
    hemisphereLight: null,
    lightPenetrationRatio: 0.75,
    shadowTraceCount: 16,
    secondShadows: true,
    dithering: true,
    fieldClampDistance: 0,
    maxTileSplits: 3,
    tileSplitThreshold: 8,
    lightBinning: true,
    lightTileSplitThreshold: 16,
    maxLightTileSplits: 3,
    globalIllumination: false,
    giProbeSpacing: 6,
    giBounce: 0.5,
    giLightInjection: 1,
    giIntensity: 1,
    giBilinearFix: false,
    giSteps: 16,
    giTemporal: 0,
  };
}

export function emptyStats(): SdfFrameStats {
  return {
    shapes: 0,
    lightsDrawn: 0,
    lightsCulled: 0,
    tiles: 0,
    tilesDrawn: 0,
    splitTiles: 0,
    chunkedTiles: 0,
    averageObjectsPerTile: 0,
    maxObjectsPerTile: 0,
    lightTiles: 0,
    maxLightsPerTile: 0,
    averageLightsPerTile: 0,
    lightProgramTypes: 0,
    drawCalls: 0,
    uploadedBytes: 0,
    variantsReady: 0,
    variantsPending: 0,
    distanceWidth: 0,
    distanceHeight: 0,
    lightsWidth: 0,
    lightsHeight: 0,
    giCascades: 0,
    giProbesX: 0,
    giProbesY: 0,
    cpuMs: 0,
  };
}
