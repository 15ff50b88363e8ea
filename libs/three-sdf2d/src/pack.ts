import type { Color, Vector2 } from 'three';
import type { ViewTransform } from './coordinates.js';
import type { PropertyLayout } from './drawables/descriptor.js';
import { reliefWidth } from './drawables/relief.js';
import type { Shape } from './drawables/shape.js';

type Values = Record<string, unknown>;

/**
 * Writes one object's properties (after its reserved slot 0) into `out` at float offset `base`.
 * Positions become view-space here, in float64, before the float32 store: no precision is lost at
 * any distance from the origin.
 */
export function packProperties(
  layout: ReadonlyArray<PropertyLayout>,
  object: object,
  view: ViewTransform,
  out: Float32Array,
  base: number,
): void {
  const values = object as Values;
  const cx = view.bottomLeft.x + 0.5 * view.size.x;
  const cy = view.bottomLeft.y + 0.5 * view.size.y;
  const o = base + 4;
  for (const p of layout) {
    const value = values[p.name];
    if (p.kind === 'float') {
      out[o + p.offset] = value as number;
    } else if (p.kind === 'color') {
      const c = value as Color;
      out[o + p.offset] = c.r;
      out[o + p.offset + 1] = c.g;
      out[o + p.offset + 2] = c.b;
    } else {
      const dx = p.kind === 'position' ? cx : 0;
      const dy = p.kind === 'position' ? cy : 0;
      if (!p.isArray) {
        // One vector: no list around it (this runs for every shape and light of every frame).
        const v = value as Vector2;
        out[o + p.offset] = v.x - dx;
        out[o + p.offset + 1] = v.y - dy;
        continue;
      }
      const list = value as Vector2[];
      for (let k = 0; k < p.count; k++) {
        const v = list[k] ?? list[list.length - 1]!;
        out[o + p.offset + 2 * k] = v.x - dx;
        out[o + p.offset + 2 * k + 1] = v.y - dy;
      }
    }
  }
}

const byte = (v: number) => Math.round(Math.min(1, Math.max(0, v)) * 255);

/** {@link packShapeColor} flags: the shape has a relief / a finite height. */
export const HAS_RELIEF = 1;
export const HAS_HEIGHT = 2;

/**
 * Slot 0 of a shape: (colour, opacity, relief width, height). The colour is RGB as one 24-bit
 * integer (r + 256 g + 65536 b, exact in float32; the field stores 8 bits per channel anyway) and
 * the opacity, or (paletteIndex, −1) for palette colours; an infinite height is −1. Returns
 * {@link HAS_RELIEF} | {@link HAS_HEIGHT} flags.
 */
export function packShapeColor(shape: Shape, out: Float32Array, base: number): number {
  if (shape.paletteIndex >= 0) {
    out[base] = shape.paletteIndex;
    out[base + 1] = -1;
  } else {
    const c = shape.color;
    out[base] = byte(c.r) + 256 * byte(c.g) + 65536 * byte(c.b);
    out[base + 1] = Math.min(1, Math.max(0, shape.opacity));
  }
  const width = reliefWidth(shape.relief, shape.descriptor.innerRadius(shape));
  const height = shape.height;
  if (Number.isNaN(height) || height < 0)
    throw new Error(`three-sdf2d: shape height must be ≥ 0 or Infinity, not ${String(height)}`);
  out[base + 2] = width;
  out[base + 3] = Number.isFinite(height) ? height : -1;
  return (width !== 0 ? HAS_RELIEF : 0) | (Number.isFinite(height) ? HAS_HEIGHT : 0);
}
