import Flatbush from 'flatbush';
import type { Aabb } from '../sdf/shapes.js';

/**
 * Static spatial index over bounding boxes (a packed Hilbert R-tree from `flatbush`). Built once
 * per world; queries write into a caller-owned array so the hot loop reuses its buffers.
 */
export class StaticIndex<T> {
  private readonly tree: Flatbush | null;
  private readonly items: readonly T[];

  /** Indexes `items` by the box `boxOf(item)` grown by `pad` on every side. */
  constructor(items: readonly T[], boxOf: (item: T) => Aabb, pad = 0) {
    this.items = items;
    if (items.length === 0) {
      this.tree = null;
      return;
    }
    const tree = new Flatbush(items.length);
    for (const item of items) {
      const b = boxOf(item);
      tree.add(b.minX - pad, b.minY - pad, b.maxX + pad, b.maxY + pad);
    }
    tree.finish();
    this.tree = tree;
  }

  /** Replaces the contents of `out` with the items whose boxes touch the query box; returns `out`. */
  query(minX: number, minY: number, maxX: number, maxY: number, out: T[]): T[] {
    out.length = 0;
    if (this.tree === null) return out;
    const hits = this.tree.search(minX, minY, maxX, maxY);
    // Sorted so iteration order, and thus float summation order, never depends on tree layout.
    hits.sort((a, b) => a - b);
    for (const i of hits) out.push(this.items[i] as T);
    return out;
  }
}
