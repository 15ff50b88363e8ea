/**
 * 2.5D shading of a shape from its own distance field (no normal maps): the shape is given a
 * height profile by the depth x below its edge (x = −d inside), and lights shade the surface
 * normal of that profile.
 *
 * - `'none'`: flat, sdf-2d's look (the default).
 * - `'dome'`: a round profile rising over the shape's inner radius (the radius of the largest disc
 *   inside it), so a circle becomes a hemisphere. `{ kind: 'dome', size }` sets that radius for
 *   shape types that do not know theirs.
 * - `{ kind: 'bevel', width }`: the same round profile within `width` of the edge, a flat top
 *   inside (flat tops shade exactly like `'none'`).
 *
 * The profile is z(x) = √(x (2W − x)) for 0 ≤ x ≤ W (W = inner radius or bevel width): steep at the
 * edge (a rim whose normal lies in the plane), level at depth W.
 */
export type Relief =
  | 'none'
  | 'dome'
  | { readonly kind: 'dome'; readonly size: number }
  | { readonly kind: 'bevel'; readonly width: number };

/** Packed relief width meaning "a dome as deep as the field's clamp distance" (size unknown). */
export const RELIEF_CLAMP_DOME = -1;

function positive(value: number, what: string): number {
  if (!Number.isFinite(value) || value <= 0)
    throw new Error(`three-sdf2d: relief ${what} must be a positive number, not ${String(value)}`);
  return value;
}

/**
 * The profile width W the distance pass receives for `relief`: 0 for none, the bevel width, or the
 * dome's size (`innerRadius` of the shape; {@link RELIEF_CLAMP_DOME} when the type gives none).
 * Throws on a malformed relief.
 */
export function reliefWidth(relief: Relief, innerRadius: number): number {
  if (relief === 'none') return 0;
  if (relief === 'dome') return innerRadius > 0 ? innerRadius : RELIEF_CLAMP_DOME;
  if (typeof relief === 'object' && relief !== null) {
    if (relief.kind === 'bevel') return positive(relief.width, 'bevel width');
    if (relief.kind === 'dome') return positive(relief.size, 'dome size');
  }
  throw new Error(`three-sdf2d: unknown relief ${JSON.stringify(relief)}`);
}
