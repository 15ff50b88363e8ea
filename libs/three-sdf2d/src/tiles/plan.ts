import { type Bounded, binTileTypes, quarter, type Rect } from './binning.js';
import { idealVariant } from './variants.js';

/** What the planner needs to know about the frame. */
export interface PlanInput {
  /** Objects per shape type. */
  readonly objects: ReadonlyArray<ArrayLike<Bounded>>;
  /** Field clamp distance D (world units). */
  readonly clamp: number;
  /** Per type: combined by −min (carves solid), so only clamp-binned. @defaultValue none */
  readonly inverted?: readonly boolean[];
  /** Variant steps per type (already limited to the uniform budget). */
  readonly steps: ReadonlyArray<readonly number[]>;
  /** Quad-tree splits allowed for an over-full tile. */
  readonly maxSplits: number;
  /** Tiles narrower than this (world units) are never split further. */
  readonly minTileSize: number;
  /**
   * Dense tiles holding more objects than this are split too (adaptive tiles: fewer objects per
   * pixel where the scene is crowded). Infinity = split only what no variant holds.
   */
  readonly splitAbove?: number;
}

/** One leaf tile of the frame with its objects per type. */
export interface PlannedTile {
  readonly tile: Rect;
  readonly lists: number[][];
  readonly counts: number[];
  /** Rounded-up counts, or undefined when some type overflows its largest step (draw in chunks). */
  readonly ideal: number[] | undefined;
  readonly depth: number;
}

/**
 * Bins objects into `tile`, splitting it into quadrants (at most `maxSplits` times) while some type
 * holds more objects than its largest variant, or the tile holds more than `splitAbove` objects. Leaves that still overflow are returned with
 * `ideal === undefined`; the renderer draws them in chunks, so no object is ever dropped.
 */
export function planTile(
  tile: Rect,
  input: PlanInput,
  out: PlannedTile[] = [],
  depth = 0,
  candidates?: ReadonlyArray<readonly number[]>,
): PlannedTile[] {
  const lists = binTileTypes(tile, input.objects, input.clamp, input.inverted ?? [], candidates);
  const counts = lists.map((l) => l.length);
  const ideal = idealVariant(counts, input.steps);
  const small = tile.x1 - tile.x0 < 2 * input.minTileSize || tile.y1 - tile.y0 < 2 * input.minTileSize;
  const total = counts.reduce((a, b) => a + b, 0);
  const crowded = ideal === undefined || total > (input.splitAbove ?? Number.POSITIVE_INFINITY);
  if (crowded && depth < input.maxSplits && !small) {
    for (const q of quarter(tile)) planTile(q, input, out, depth + 1, lists);
    return out;
  }
  out.push({ tile, lists, counts, ideal, depth });
  return out;
}
