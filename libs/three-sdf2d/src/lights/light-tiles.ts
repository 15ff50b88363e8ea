import type { LightReach } from './reach.js';
import { type Rect, reachBox, reachMeetsRect } from './reach-tests.js';

/** What {@link LightTiles.build} needs besides the lights. */
export interface LightTileOptions {
  /** World rectangle of the view. */
  readonly area: Rect;
  /** Base grid: `n × n` tiles. */
  readonly n: number;
  /** A tile reached by more lights than this is split in four (up to `maxSplits` times). */
  readonly splitAbove: number;
  readonly maxSplits: number;
}

/**
 * CPU light binning: which lights reach which tile of the view (exact circle / cone / capsule vs
 * rectangle tests), with over-full tiles split quad-tree fashion. No light is ever dropped: a tile
 * that is still over-full at the last split just has a longer list.
 *
 * The result is a grid at the finest split level (`grid × grid` cells, row 0 at the bottom); every
 * cell holds (offset, count) of its leaf tile's run in one flat index list. The light shader reads
 * its cell and loops over that run only.
 */
export class LightTiles {
  /** Cells per side of the finest grid. */
  grid = 1;
  /** (offset, count) per cell, `grid × grid × 2` floats in use. */
  header = new Float32Array(2);
  /** Light indices of every leaf's run, `length` in use. */
  list = new Float32Array(256);
  length = 0;
  /** Leaf tiles, split leaves and the longest / mean run of the last build. */
  leaves = 0;
  splitLeaves = 0;
  maxPerTile = 0;
  averagePerTile = 0;
  /**
   * Light lists per base tile, and per split depth and child, with their counts: written by index
   * and never shortened, so a steady frame reallocates none of them.
   */
  private readonly base: number[][] = [];
  private baseCounts = new Int32Array(1);
  private readonly scratch: number[][][] = [];
  private readonly box: Rect = { x0: 0, y0: 0, x1: 0, y1: 0 };
  private readonly cell: Rect = { x0: 0, y0: 0, x1: 0, y1: 0 };

  /** Bins `count` lights of `reaches` (indices into it are what the list stores). */
  build(reaches: readonly LightReach[], count: number, o: LightTileOptions): void {
    const n = Math.max(1, Math.round(o.n));
    const splits = Math.max(0, Math.round(o.maxSplits));
    this.grid = n << splits;
    if (this.header.length < this.grid * this.grid * 2)
      this.header = new Float32Array(this.grid * this.grid * 2);
    this.length = 0;
    this.leaves = 0;
    this.splitLeaves = 0;
    this.maxPerTile = 0;
    let total = 0;
    const { x0, y0, x1, y1 } = o.area;
    const w = (x1 - x0) / n;
    const h = (y1 - y0) / n;
    while (this.base.length < n * n) this.base.push([]);
    if (this.baseCounts.length < n * n) this.baseCounts = new Int32Array(n * n);
    const counts = this.baseCounts;
    counts.fill(0, 0, n * n);
    const clampCell = (v: number) => Math.min(n - 1, Math.max(0, Math.floor(v)));
    for (let i = 0; i < count; i++) {
      const reach = reaches[i]!;
      const b = reachBox(reach, this.box);
      if (b.x1 <= x0 || b.x0 >= x1 || b.y1 <= y0 || b.y0 >= y1) continue;
      const cx0 = clampCell((b.x0 - x0) / w);
      const cx1 = clampCell((b.x1 - x0) / w);
      const cy0 = clampCell((b.y0 - y0) / h);
      const cy1 = clampCell((b.y1 - y0) / h);
      for (let cy = cy0; cy <= cy1; cy++) {
        for (let cx = cx0; cx <= cx1; cx++) {
          this.setCell(x0 + cx * w, y0 + cy * h, w, h);
          const c = cy * n + cx;
          if (reachMeetsRect(reach, this.cell)) this.base[c]![counts[c]!++] = i;
        }
      }
    }
    const size = 1 << splits;
    for (let cy = 0; cy < n; cy++) {
      for (let cx = 0; cx < n; cx++) {
        const c = cy * n + cx;
        total += this.leaf(
          reaches,
          this.base[c]!,
          counts[c]!,
          x0 + cx * w,
          y0 + cy * h,
          w,
          h,
          cx * size,
          cy * size,
          size,
          0,
          o,
        );
      }
    }
    this.averagePerTile = this.leaves > 0 ? total / this.leaves : 0;
  }

  private setCell(x: number, y: number, w: number, h: number): Rect {
    this.cell.x0 = x;
    this.cell.y0 = y;
    this.cell.x1 = x + w;
    this.cell.y1 = y + h;
    return this.cell;
  }

  /** Splits or stores one tile; returns the lights stored for it (summed over its leaves). */
  private leaf(
    reaches: readonly LightReach[],
    list: readonly number[],
    /** Entries of `list` in use. */
    count: number,
    x: number,
    y: number,
    w: number,
    h: number,
    gx: number,
    gy: number,
    size: number,
    depth: number,
    o: LightTileOptions,
  ): number {
    if (count > o.splitAbove && size > 1) {
      while (this.scratch.length <= depth) this.scratch.push([[], [], [], []]);
      const children = this.scratch[depth]!;
      const half = size >> 1;
      let total = 0;
      for (let k = 0; k < 4; k++) {
        const child = children[k]!;
        const kx = k & 1;
        const ky = k >> 1;
        this.setCell(x + 0.5 * kx * w, y + 0.5 * ky * h, 0.5 * w, 0.5 * h);
        let kept = 0;
        for (let j = 0; j < count; j++) {
          const i = list[j]!;
          if (reachMeetsRect(reaches[i]!, this.cell)) child[kept++] = i;
        }
        total += this.leaf(
          reaches,
          child,
          kept,
          x + 0.5 * kx * w,
          y + 0.5 * ky * h,
          0.5 * w,
          0.5 * h,
          gx + kx * half,
          gy + ky * half,
          half,
          depth + 1,
          o,
        );
      }
      return total;
    }
    this.leaves++;
    if (depth > 0) this.splitLeaves++;
    this.maxPerTile = Math.max(this.maxPerTile, count);
    const offset = this.length;
    if (this.list.length < offset + count) {
      const grown = new Float32Array(Math.max(2 * this.list.length, offset + count));
      grown.set(this.list.subarray(0, offset));
      this.list = grown;
    }
    for (let k = 0; k < count; k++) this.list[offset + k] = list[k]!;
    this.length += count;
    for (let j = gy; j < gy + size; j++) {
      for (let i = gx; i < gx + size; i++) {
        const c = 2 * (j * this.grid + i);
        this.header[c] = offset;
        this.header[c + 1] = count;
      }
    }
    return count;
  }
}
