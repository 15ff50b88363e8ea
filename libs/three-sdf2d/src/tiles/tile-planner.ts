import { Vector2 } from 'three';
import type { Rect } from './binning.js';
import type { PlanInput, PlannedTile } from './plan.js';
import { roundUp } from './variants.js';

/** A leaf the planner owns and refills: {@link PlannedTile} with writable fields. */
interface PooledTile {
  tile: Rect;
  lists: number[][];
  counts: number[];
  ideal: number[] | undefined;
  idealCounts: number[];
  depth: number;
}

/**
 * {@link planTile} over a whole grid with no per-frame allocation once warm: each split depth bins
 * into its own typed scratch (object indices and their lower bounds), and only the leaves are
 * written out, into tile records and lists reused frame after frame. The lists, their order and
 * the splits are exactly planTile's (a unit test compares them), so the images do not change.
 */
export class TilePlanner {
  /** The leaves of the last {@link plan}, `count` in use (the array and its records are reused). */
  readonly leaves: PlannedTile[] = [];
  count = 0;
  private readonly pool: PooledTile[] = [];
  /** Per depth, per type: candidate indices and how many. */
  private indices: Int32Array[][] = [];
  private counts: number[][] = [];
  /** Per depth: lower bounds of the kept non-inverted candidates, in order. */
  private bounds: Float64Array[] = [];
  /** Per depth: the four child rectangles. */
  private readonly quads: Rect[][] = [];
  private readonly center = new Vector2();
  private readonly base: Rect = { x0: 0, y0: 0, x1: 0, y1: 0 };

  /** Plans `area` cut into `n × n` tiles; the leaves are {@link leaves}`[0, count)`. */
  plan(area: Rect, n: number, input: PlanInput): void {
    this.count = 0;
    this.ensure(input);
    const w = (area.x1 - area.x0) / n;
    const h = (area.y1 - area.y0) / n;
    const tile = this.base;
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        // Same edges as gridTiles (the last column and row end exactly on the area).
        tile.x0 = area.x0 + i * w;
        tile.y0 = area.y0 + j * h;
        tile.x1 = i === n - 1 ? area.x1 : area.x0 + (i + 1) * w;
        tile.y1 = j === n - 1 ? area.y1 : area.y0 + (j + 1) * h;
        this.node(tile, input, 0);
      }
    }
    this.leaves.length = this.count;
  }

  private node(tile: Rect, input: PlanInput, depth: number): void {
    const types = input.objects.length;
    const total = this.bin(tile, input, depth);
    const counts = this.counts[depth]!;
    let fits = true;
    for (let t = 0; t < types && fits; t++)
      fits = counts[t] === 0 || roundUp(counts[t]!, input.steps[t]!) !== undefined;
    const small = tile.x1 - tile.x0 < 2 * input.minTileSize || tile.y1 - tile.y0 < 2 * input.minTileSize;
    const crowded = !fits || total > (input.splitAbove ?? Number.POSITIVE_INFINITY);
    if (crowded && depth < input.maxSplits && !small) {
      while (this.quads.length <= depth)
        this.quads.push([0, 1, 2, 3].map(() => ({ x0: 0, y0: 0, x1: 0, y1: 0 })));
      const q = this.quads[depth]!;
      const mx = 0.5 * (tile.x0 + tile.x1);
      const my = 0.5 * (tile.y0 + tile.y1);
      // quarter()'s order: bottom-left, bottom-right, top-left, top-right.
      for (let k = 0; k < 4; k++) {
        const r = q[k]!;
        r.x0 = k & 1 ? mx : tile.x0;
        r.x1 = k & 1 ? tile.x1 : mx;
        r.y0 = k & 2 ? my : tile.y0;
        r.y1 = k & 2 ? tile.y1 : my;
        this.node(r, input, depth + 1);
      }
      return;
    }
    this.emit(tile, input, depth, fits);
  }

  /** binTileTypes into depth `depth`'s scratch, from depth − 1's lists (all objects at 0). */
  private bin(tile: Rect, input: PlanInput, depth: number): number {
    const types = input.objects.length;
    const inverted = input.inverted ?? [];
    const center = this.center.set(0.5 * (tile.x0 + tile.x1), 0.5 * (tile.y0 + tile.y1));
    const half = 0.5 * Math.hypot(tile.x1 - tile.x0, tile.y1 - tile.y0);
    const reach = half + input.clamp;
    const out = this.indices[depth]!;
    const counts = this.counts[depth]!;
    const bounds = this.bounds[depth]!;
    let upper = Number.POSITIVE_INFINITY;
    let b = 0;
    for (let t = 0; t < types; t++) {
      const list = input.objects[t]!;
      const from = depth > 0 ? this.indices[depth - 1]![t]! : null;
      const n = from ? this.counts[depth - 1]![t]! : list.length;
      const into = out[t]!;
      let kept = 0;
      for (let k = 0; k < n; k++) {
        const i = from ? from[k]! : k;
        const object = list[i]!;
        const lb = object.lowerBound(center);
        if (lb >= reach) continue;
        into[kept++] = i;
        if (inverted[t]) continue;
        bounds[b++] = lb;
        const ub = object.upperBound?.(center);
        if (ub !== undefined && ub < upper) upper = ub;
      }
      counts[t] = kept;
    }
    const limit = upper + 2 * half;
    let total = 0;
    b = 0;
    for (let t = 0; t < types; t++) {
      if (limit < reach && !inverted[t]) {
        const into = out[t]!;
        let kept = 0;
        for (let k = 0; k < counts[t]!; k++) if (bounds[b++]! < limit) into[kept++] = into[k]!;
        counts[t] = kept;
      }
      total += counts[t]!;
    }
    return total;
  }

  /** Writes depth `depth`'s lists as the next leaf. */
  private emit(tile: Rect, input: PlanInput, depth: number, fits: boolean): void {
    const types = input.objects.length;
    if (this.pool.length <= this.count) {
      this.pool.push({
        tile: { x0: 0, y0: 0, x1: 0, y1: 0 },
        lists: [],
        counts: [],
        ideal: undefined,
        idealCounts: [],
        depth: 0,
      });
    }
    const leaf = this.pool[this.count]!;
    this.leaves[this.count++] = leaf;
    leaf.tile.x0 = tile.x0;
    leaf.tile.y0 = tile.y0;
    leaf.tile.x1 = tile.x1;
    leaf.tile.y1 = tile.y1;
    leaf.depth = depth;
    leaf.lists.length = types;
    leaf.counts.length = types;
    leaf.idealCounts.length = types;
    for (let t = 0; t < types; t++) {
      const c = this.counts[depth]![t]!;
      const from = this.indices[depth]![t]!;
      if (!leaf.lists[t]) leaf.lists[t] = [];
      const list = leaf.lists[t]!;
      for (let k = 0; k < c; k++) list[k] = from[k]!;
      list.length = c;
      leaf.counts[t] = c;
      leaf.idealCounts[t] = c === 0 ? 0 : (roundUp(c, input.steps[t]!) ?? 0);
    }
    leaf.ideal = fits ? leaf.idealCounts : undefined;
  }

  /** Scratch for every depth and type, each as long as the type's object list. */
  private ensure(input: PlanInput): void {
    const types = input.objects.length;
    let objects = 0;
    for (const list of input.objects) objects += list.length;
    for (let d = 0; d <= input.maxSplits; d++) {
      this.indices[d] ??= [];
      this.counts[d] ??= [];
      if ((this.bounds[d]?.length ?? -1) < objects)
        this.bounds[d] = new Float64Array(Math.max(16, 2 * objects));
      for (let t = 0; t < types; t++) {
        const need = input.objects[t]!.length;
        if ((this.indices[d]![t]?.length ?? -1) < need)
          this.indices[d]![t] = new Int32Array(Math.max(16, 2 * need));
        this.counts[d]![t] ??= 0;
      }
    }
  }
}
