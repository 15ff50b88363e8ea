/**
 * Signed distance functions of 2D primitives, evaluated on the CPU (negative inside). Scalar
 * arguments instead of vector objects so the physics hot loop allocates nothing.
 */

/** A point or vector in world units (y up). */
export interface Vec2 {
  x: number;
  y: number;
}

/** Axis-aligned bounding box. */
export interface Aabb {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

/** Distance from (px, py) to a circle of radius r centred at (cx, cy). */
export function circleSdf(px: number, py: number, cx: number, cy: number, r: number): number {
  return Math.hypot(px - cx, py - cy) - r;
}

/** Distance to a capsule: the segment (ax, ay)–(bx, by) thickened by r. */
export function capsuleSdf(
  px: number,
  py: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  r: number,
): number {
  const dx = bx - ax;
  const dy = by - ay;
  const wx = px - ax;
  const wy = py - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 > 0 ? Math.min(1, Math.max(0, (wx * dx + wy * dy) / len2)) : 0;
  return Math.hypot(wx - dx * t, wy - dy * t) - r;
}

/**
 * Signed distance to a simple polygon given as interleaved coordinates [x0, y0, x1, y1, …]
 * (either winding). Exact: the nearest edge gives the magnitude, a crossing count the sign.
 */
export function polygonSdf(px: number, py: number, xy: ArrayLike<number>): number {
  const n = xy.length >> 1;
  let best = Number.POSITIVE_INFINITY;
  let inside = false;
  let jx = xy[(n - 1) * 2] as number;
  let jy = xy[(n - 1) * 2 + 1] as number;
  for (let i = 0; i < n; i++) {
    const ix = xy[i * 2] as number;
    const iy = xy[i * 2 + 1] as number;
    const ex = jx - ix;
    const ey = jy - iy;
    const wx = px - ix;
    const wy = py - iy;
    const len2 = ex * ex + ey * ey;
    const t = len2 > 0 ? Math.min(1, Math.max(0, (wx * ex + wy * ey) / len2)) : 0;
    const qx = wx - ex * t;
    const qy = wy - ey * t;
    const d2 = qx * qx + qy * qy;
    if (d2 < best) best = d2;
    // Ray cast toward +x: count edges straddling py whose crossing lies right of px.
    if (iy > py !== jy > py && px < ix + ((py - iy) * ex) / ey) inside = !inside;
    jx = ix;
    jy = iy;
  }
  const d = Math.sqrt(best);
  return inside ? -d : d;
}

/** A scalar field of the plane, e.g. `(x, y) => polygonSdf(x, y, xy)`. */
export type Field2 = (x: number, y: number) => number;

/**
 * Unit normal (gradient direction) of a field at (x, y) by central differences with step eps,
 * written into `out` (returned). Falls back to (0, 1) where the gradient vanishes. The one SDF
 * normal of game-core: {@link sdfNormalWith} is the same for a field that takes a context (the
 * physics' planets, without a closure per call).
 */
export function sdfNormal(field: Field2, x: number, y: number, eps: number, out: Vec2): Vec2 {
  return sdfNormalWith(callField, field, x, y, eps, out);
}

/** A field evaluated with a context, e.g. `(planets, x, y) => planetsSdf(planets, planets.length, x, y)`. */
export type FieldWith<C> = (context: C, x: number, y: number) => number;

/** {@link sdfNormal} of `field(context, ·, ·)`. */
export function sdfNormalWith<C>(
  field: FieldWith<C>,
  context: C,
  x: number,
  y: number,
  eps: number,
  out: Vec2,
): Vec2 {
  const gx = field(context, x + eps, y) - field(context, x - eps, y);
  const gy = field(context, x, y + eps) - field(context, x, y - eps);
  const len = Math.sqrt(gx * gx + gy * gy);
  if (len < 1e-12) {
    out.x = 0;
    out.y = 1;
  } else {
    out.x = gx / len;
    out.y = gy / len;
  }
  return out;
}

const callField: FieldWith<Field2> = (field, x, y) => field(x, y);

/** Bounding box of interleaved coordinates grown by `pad`. */
export function aabbOf(xy: ArrayLike<number>, pad = 0): Aabb {
  let minX = Number.POSITIVE_INFINITY;
  let minY = Number.POSITIVE_INFINITY;
  let maxX = Number.NEGATIVE_INFINITY;
  let maxY = Number.NEGATIVE_INFINITY;
  for (let i = 0; i < xy.length; i += 2) {
    const x = xy[i] as number;
    const y = xy[i + 1] as number;
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
  }
  return { minX: minX - pad, minY: minY - pad, maxX: maxX + pad, maxY: maxY + pad };
}

/** Whether two boxes overlap (touching counts). */
export function aabbOverlaps(a: Aabb, b: Aabb): boolean {
  return a.minX <= b.maxX && a.maxX >= b.minX && a.minY <= b.maxY && a.maxY >= b.minY;
}
