import { Color, type ColorRepresentation, type Vector2 } from 'three';
import type { ShapeDescriptor } from './descriptor.js';
import type { Relief } from './relief.js';

/** Colour options shared by every shape. */
export interface ShapeColorOptions {
  /** Fixed colour. @defaultValue white */
  color?: ColorRepresentation;
  /** Fixed opacity of the colour (0–1). @defaultValue 1 */
  opacity?: number;
  /** Palette entry to use instead of `color`; −1 means "use `color`". @defaultValue −1 */
  paletteIndex?: number;
  /** Light the shape gives off in GI mode (linear RGB, see `settings.globalIllumination`). @defaultValue black */
  emission?: ColorRepresentation;
  /** Multiplier of `emission` (radiance = emission × intensity). @defaultValue 1 */
  emissionIntensity?: number;
  /** 2.5D shading from the field: `'none'`, `'dome'` or `{ kind: 'bevel', width }`. @defaultValue `'none'` */
  relief?: Relief;
  /** Occluder height (world units) for lights with a `height`; `Infinity`: endless shadows. @defaultValue Infinity */
  height?: number;
}

/**
 * Base class of every drawable shape. Fields are public and mutable (no allocation needed to move a
 * shape); the renderer reads them at every `render()`.
 */
export abstract class Shape {
  /** The shape type: GLSL, property layout, lower bound. */
  abstract readonly descriptor: ShapeDescriptor<this>;
  /** Fixed colour, used when `paletteIndex < 0`. */
  color: Color;
  opacity: number;
  /** Palette entry (0 … paletteSize − 1), or −1 for the fixed `color`. */
  paletteIndex: number;
  /** Light given off in GI mode (linear RGB); black: none. Smooth-union types (`MetaCircle`) blend their members' emission like their colours. */
  emission: Color;
  /** Multiplier of {@link emission}. */
  emissionIntensity: number;
  /** Hidden shapes are skipped on the CPU. */
  visible = true;
  /**
   * Height profile the lights shade (see {@link Relief}): lights then use N·L inside the shape
   * (rim light, highlights). `'none'` is sdf-2d's flat look.
   */
  relief: Relief;
  /**
   * Height above the ground plane (world units): a light at `height` h_L is hidden from a pixel
   * only while the ray from the pixel up to the light is below this, so the shadow is bounded
   * (about h·D / (h_L − h) long for a light D away). `Infinity` (the default): sdf-2d's endless
   * shadows; `0`: a flat decal that casts none.
   */
  height: number;

  constructor(options: ShapeColorOptions = {}) {
    this.color = new Color(options.color ?? 0xffffff);
    this.opacity = options.opacity ?? 1;
    this.paletteIndex = options.paletteIndex ?? -1;
    this.emission = new Color(options.emission ?? 0x000000);
    this.emissionIntensity = options.emissionIntensity ?? 1;
    this.relief = options.relief ?? 'none';
    this.height = options.height ?? Number.POSITIVE_INFINITY;
  }

  /** A lower bound of the distance from world point `p` to this shape (never above the truth). */
  lowerBound(p: Vector2): number {
    return this.descriptor.lowerBound(this, p);
  }

  /** An upper bound of that distance (never below the truth; `Infinity` when unknown). */
  upperBound(p: Vector2): number {
    return this.descriptor.upperBound(this, p);
  }
}

/** Distance from `p` to the segment a–b (CPU helper for lower bounds). */
export function segmentDistance(p: Vector2, a: Vector2, b: Vector2): number {
  const ex = b.x - a.x;
  const ey = b.y - a.y;
  const wx = p.x - a.x;
  const wy = p.y - a.y;
  const ee = ex * ex + ey * ey;
  const t = ee > 0 ? Math.min(1, Math.max(0, (wx * ex + wy * ey) / ee)) : 0;
  return Math.hypot(wx - ex * t, wy - ey * t);
}
