import { Vector2 } from 'three';

/** An axis-aligned rectangle in world units. */
export interface Rect {
  x0: number;
  y0: number;
  x1: number;
  y1: number;
}

/** Anything with a CPU lower bound of its distance (world units), and optionally an upper bound. */
export interface Bounded {
  lowerBound(p: Vector2): number;
  upperBound?(p: Vector2): number;
}

/** Cuts `area` into `columns × rows` equal tiles, row by row from the bottom-left. */
export function gridTiles(area: Rect, columns: number, rows: number): Rect[] {
  const tiles: Rect[] = [];
  const w = (area.x1 - area.x0) / columns;
  const h = (area.y1 - area.y0) / rows;
  for (let j = 0; j < rows; j++) {
    for (let i = 0; i < columns; i++) {
      tiles.push({
        x0: area.x0 + i * w,
        y0: area.y0 + j * h,
        x1: i === columns - 1 ? area.x1 : area.x0 + (i + 1) * w,
        y1: j === rows - 1 ? area.y1 : area.y0 + (j + 1) * h,
      });
    }
  }
  return tiles;
}

/** Splits a tile into its four quadrants. */
export function quarter(t: Rect): Rect[] {
  const mx = 0.5 * (t.x0 + t.x1);
  const my = 0.5 * (t.y0 + t.y1);
  return [
    { x0: t.x0, y0: t.y0, x1: mx, y1: my },
    { x0: mx, y0: t.y0, x1: t.x1, y1: my },
    { x0: t.x0, y0: my, x1: mx, y1: t.y1 },
    { x0: mx, y0: my, x1: t.x1, y1: t.y1 },
  ];
}

const center = new Vector2();

/**
 * Indices (into `objects`, restricted to `candidates` when given) of the objects that can change the
 * clamped field `clamp(min dᵢ, −D, D)` somewhere inside `tile`.
 *
 * Why this is exact: for an object left out, lb(c) ≥ r + D, so at any point q of the tile
 * d(q) ≥ d(c) − |q − c| ≥ lb(c) − r ≥ D, i.e. it could only ever contribute the clamp value.
 * So a tiled field equals the single-tile field, with no seams.
 */
export function binTile(
  tile: Rect,
  objects: ArrayLike<Bounded>,
  clampDistance: number,
  candidates?: ArrayLike<number>,
): number[] {
  // An inverted type is binned by the clamp distance alone.
  return binTileTypes(tile, [objects], clampDistance, [true], candidates && [candidates])[0]!;
}

const lowerBounds: number[] = [];

/**
 * {@link binTile} for every type at once, then tighter: objects of non-inverted types that cannot
 * be the nearest anywhere in the tile are dropped too.
 *
 * Why this is exact: with c the tile centre and h its half diagonal, the field anywhere in the tile
 * is at most U = min ubᵢ(c) + h (it is a min, or a smooth union, below every member's distance, and
 * distances are 1-Lipschitz). An object with lb(c) ≥ U + h is at least U away from every point of
 * the tile, so it is never nearer than what is already there. In crowded scenes U is far below the
 * clamp, and tiles hold a fraction of the objects. Inverted types (−min) are only clamp-binned.
 */
export function binTileTypes(
  tile: Rect,
  objects: ReadonlyArray<ArrayLike<Bounded>>,
  clampDistance: number,
  inverted: readonly boolean[],
  candidates?: ReadonlyArray<ArrayLike<number>>,
): number[][] {
  center.set(0.5 * (tile.x0 + tile.x1), 0.5 * (tile.y0 + tile.y1));
  const half = 0.5 * Math.hypot(tile.x1 - tile.x0, tile.y1 - tile.y0);
  const reach = half + clampDistance;
  let upper = Number.POSITIVE_INFINITY;
  const lists: number[][] = [];
  lowerBounds.length = 0;
  objects.forEach((list, t) => {
    const out: number[] = [];
    const from = candidates?.[t];
    const n = from ? from.length : list.length;
    for (let k = 0; k < n; k++) {
      const i = from ? from[k]! : k;
      const object = list[i]!;
      const lb = object.lowerBound(center);
      if (lb >= reach) continue;
      out.push(i);
      if (inverted[t]) continue;
      lowerBounds.push(lb);
      const ub = object.upperBound?.(center);
      if (ub !== undefined && ub < upper) upper = ub;
    }
    lists.push(out);
  });
  const limit = upper + 2 * half;
  if (limit >= reach) return lists;
  let b = 0;
  lists.forEach((out, t) => {
    if (inverted[t]) return;
    let kept = 0;
    for (let k = 0; k < out.length; k++) if (lowerBounds[b++]! < limit) out[kept++] = out[k]!;
    out.length = kept;
  });
  return lists;
}
