import type { LightReach } from './reach.js';

/** An axis-aligned rectangle, world units. */
export interface Rect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** Distance from a point to a rectangle (0 inside). */
function pointRect(x: number, y: number, r: Rect): number {
  return Math.hypot(Math.max(r.x0 - x, 0, x - r.x1), Math.max(r.y0 - y, 0, y - r.y1));
}

function pointSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const ex = bx - ax;
  const ey = by - ay;
  const len2 = ex * ex + ey * ey;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((px - ax) * ex + (py - ay) * ey) / len2)) : 0;
  return Math.hypot(px - ax - t * ex, py - ay - t * ey);
}

/** Whether segment a–b meets the rectangle (Liang–Barsky clip). */
function segmentMeetsRect(ax: number, ay: number, bx: number, by: number, r: Rect): boolean {
  let t0 = 0;
  let t1 = 1;
  const dx = bx - ax;
  const dy = by - ay;
  const edges = [
    [-dx, ax - r.x0],
    [dx, r.x1 - ax],
    [-dy, ay - r.y0],
    [dy, r.y1 - ay],
  ] as const;
  for (const [p, q] of edges) {
    if (p === 0) {
      if (q < 0) return false;
    } else {
      const t = q / p;
      if (p < 0) t0 = Math.max(t0, t);
      else t1 = Math.min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}

/** Exact distance between segment a–b and a rectangle (0 when they meet). */
export function segmentRectDistance(ax: number, ay: number, bx: number, by: number, r: Rect): number {
  if (segmentMeetsRect(ax, ay, bx, by, r)) return 0;
  return Math.min(
    pointRect(ax, ay, r),
    pointRect(bx, by, r),
    pointSegment(r.x0, r.y0, ax, ay, bx, by),
    pointSegment(r.x1, r.y0, ax, ay, bx, by),
    pointSegment(r.x0, r.y1, ax, ay, bx, by),
    pointSegment(r.x1, r.y1, ax, ay, bx, by),
  );
}

// Scratch polygons for the wedge clip (a rectangle clipped by two half-planes has ≤ 6 vertices).
const polyA = new Float64Array(32);
const polyB = new Float64Array(32);

/** Clips polygon `src` (n vertices) to cross(u, v − c) ≥ 0 (sign s) into `dst`; returns its count. */
function clip(
  src: Float64Array,
  n: number,
  dst: Float64Array,
  cx: number,
  cy: number,
  ux: number,
  uy: number,
  s: number,
): number {
  let m = 0;
  for (let i = 0; i < n; i++) {
    const ax = src[2 * i]!;
    const ay = src[2 * i + 1]!;
    const j = (i + 1) % n;
    const bx = src[2 * j]!;
    const by = src[2 * j + 1]!;
    const da = s * (ux * (ay - cy) - uy * (ax - cx));
    const db = s * (ux * (by - cy) - uy * (bx - cx));
    if (da >= 0) {
      dst[2 * m] = ax;
      dst[2 * m + 1] = ay;
      m++;
    }
    if (da >= 0 !== db >= 0) {
      const t = da / (da - db);
      dst[2 * m] = ax + t * (bx - ax);
      dst[2 * m + 1] = ay + t * (by - ay);
      m++;
    }
  }
  return m;
}

/**
 * Whether the wedge of directions from angle `lo` to `hi` (≤ π apart) around apex c, cut at
 * `radius`, meets the rectangle: the rectangle clipped to the wedge (convex) must come nearer
 * than `radius` to the apex.
 */
function wedgeMeetsRect(cx: number, cy: number, lo: number, hi: number, radius: number, r: Rect): boolean {
  polyA.set([r.x0, r.y0, r.x1, r.y0, r.x1, r.y1, r.x0, r.y1]);
  let n = clip(polyA, 4, polyB, cx, cy, Math.cos(lo), Math.sin(lo), 1);
  if (n === 0) return false;
  n = clip(polyB, n, polyA, cx, cy, Math.cos(hi), Math.sin(hi), -1);
  if (n === 0) return false;
  let nearest = Number.POSITIVE_INFINITY;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    nearest = Math.min(
      nearest,
      pointSegment(cx, cy, polyA[2 * i]!, polyA[2 * i + 1]!, polyA[2 * j]!, polyA[2 * j + 1]!),
    );
  }
  return nearest < radius;
}

/** Exact test: does the light's reach meet the rectangle? */
export function reachMeetsRect(reach: LightReach, r: Rect): boolean {
  switch (reach.kind) {
    case 'none':
      return false;
    case 'everywhere':
      return true;
    case 'circle':
      return pointRect(reach.x, reach.y, r) < reach.radius;
    case 'capsule':
      return segmentRectDistance(reach.x, reach.y, reach.x2, reach.y2, r) < reach.radius;
    case 'cone': {
      if (!(pointRect(reach.x, reach.y, r) < reach.radius)) return false;
      if (reach.x >= r.x0 && reach.x <= r.x1 && reach.y >= r.y0 && reach.y <= r.y1) return true;
      const axis = Math.atan2(reach.dy, reach.dx);
      const h = reach.halfAngle;
      // A wedge wider than π is not convex: test its two halves.
      if (h <= 0.5 * Math.PI) return wedgeMeetsRect(reach.x, reach.y, axis - h, axis + h, reach.radius, r);
      return (
        wedgeMeetsRect(reach.x, reach.y, axis - h, axis, reach.radius, r) ||
        wedgeMeetsRect(reach.x, reach.y, axis, axis + h, reach.radius, r)
      );
    }
  }
}

/** Bounding box of a reach into `out` (infinite for `everywhere`). */
export function reachBox(reach: LightReach, out: Rect): Rect {
  const x0 = reach.kind === 'capsule' ? Math.min(reach.x, reach.x2) : reach.x;
  const x1 = reach.kind === 'capsule' ? Math.max(reach.x, reach.x2) : reach.x;
  const y0 = reach.kind === 'capsule' ? Math.min(reach.y, reach.y2) : reach.y;
  const y1 = reach.kind === 'capsule' ? Math.max(reach.y, reach.y2) : reach.y;
  const r = reach.kind === 'everywhere' ? Number.POSITIVE_INFINITY : reach.radius;
  out.x0 = x0 - r;
  out.x1 = x1 + r;
  out.y0 = y0 - r;
  out.y1 = y1 + r;
  return out;
}
