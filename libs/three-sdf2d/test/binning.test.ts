import { Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { Circle, Hexagon } from '../src/drawables/circles.js';
import { Capsule } from '../src/drawables/segments.js';
import type { Shape } from '../src/drawables/shape.js';
import { binTile, binTileTypes, gridTiles, quarter, type Rect } from '../src/tiles/binning.js';
import { planTile } from '../src/tiles/plan.js';
import { seededRandom as random } from './random.js';

function circles(n: number, seed = 1, area = 1000, maxR = 30): Circle[] {
  const rnd = random(seed);
  return Array.from(
    { length: n },
    () => new Circle(new Vector2(rnd() * area, rnd() * area), 1 + rnd() * maxR),
  );
}

/** Minimum true distance over a dense sample of the tile. */
function minDistanceIn(tile: Rect, c: Circle): number {
  let min = Number.POSITIVE_INFINITY;
  const p = new Vector2();
  for (let i = 0; i <= 20; i++) {
    for (let j = 0; j <= 20; j++) {
      p.set(tile.x0 + ((tile.x1 - tile.x0) * i) / 20, tile.y0 + ((tile.y1 - tile.y0) * j) / 20);
      min = Math.min(min, p.distanceTo(c.center) - c.radius);
    }
  }
  return min;
}

/** Exact field of `objects` (true distances on the CPU: every test shape has upper = lower bound or a closed form), clamped. */
function fieldAt(p: Vector2, objects: Shape[], clamp: number): number {
  let d = clamp;
  for (const o of objects) d = Math.min(d, trueDistance(o, p));
  return Math.max(-clamp, d);
}

function trueDistance(o: Shape, p: Vector2): number {
  if (o instanceof Hexagon) {
    // Flat-topped regular hexagon, the GLSL function on the CPU.
    const r = o.radius * 0.866025404;
    let qx = Math.abs(p.x - o.center.x);
    let qy = Math.abs(p.y - o.center.y);
    const kx = -0.866025404;
    const ky = 0.5;
    const kz = 0.577350269;
    const dot = Math.min(kx * qx + ky * qy, 0);
    qx -= 2 * dot * kx;
    qy -= 2 * dot * ky;
    qx -= Math.min(Math.max(qx, -kz * r), kz * r);
    qy -= r;
    return Math.hypot(qx, qy) * Math.sign(qy);
  }
  return o.lowerBound(p); // circles and capsules: the lower bound is exact
}

function samplePoints(tile: Rect, n = 12): Vector2[] {
  const out: Vector2[] = [];
  for (let i = 0; i <= n; i++)
    for (let j = 0; j <= n; j++)
      out.push(new Vector2(tile.x0 + ((tile.x1 - tile.x0) * i) / n, tile.y0 + ((tile.y1 - tile.y0) * j) / n));
  return out;
}

describe('gridTiles', () => {
  it('covers the area exactly, row by row from the bottom-left', () => {
    const area = { x0: -10, y0: 5, x1: 310, y1: 205 };
    const tiles = gridTiles(area, 8, 4);
    expect(tiles).toHaveLength(32);
    expect(tiles[0]).toEqual({ x0: -10, y0: 5, x1: 30, y1: 55 });
    expect(tiles[31]!.x1).toBe(310);
    expect(tiles[31]!.y1).toBe(205);
    const areaSum = tiles.reduce((a, t) => a + (t.x1 - t.x0) * (t.y1 - t.y0), 0);
    expect(areaSum).toBeCloseTo(320 * 200, 6);
    // Neighbours share edges exactly (no seams or overlaps).
    expect(tiles[0]!.x1).toBe(tiles[1]!.x0);
    expect(tiles[0]!.y1).toBe(tiles[8]!.y0);
  });

  it('quarters a tile into four exact children', () => {
    const q = quarter({ x0: 0, y0: 0, x1: 4, y1: 2 });
    expect(q.map((t) => [t.x0, t.y0, t.x1, t.y1])).toEqual([
      [0, 0, 2, 1],
      [2, 0, 4, 1],
      [0, 1, 2, 2],
      [2, 1, 4, 2],
    ]);
  });
});

describe('binTile', () => {
  it('keeps every object that comes closer than the clamp distance anywhere in the tile', () => {
    const objects = circles(400, 3);
    const clamp = 40;
    for (const tile of gridTiles({ x0: 0, y0: 0, x1: 1000, y1: 1000 }, 8, 8)) {
      const kept = new Set(binTile(tile, objects, clamp));
      objects.forEach((c, i) => {
        if (!kept.has(i)) expect(minDistanceIn(tile, c)).toBeGreaterThanOrEqual(clamp - 1e-9);
      });
      // And it does cull: a tile sees far fewer than all objects.
      expect(kept.size).toBeLessThan(objects.length / 4);
    }
  });

  it('restricts to candidates', () => {
    const objects = circles(50, 5);
    const all = binTile({ x0: 0, y0: 0, x1: 1000, y1: 1000 }, objects, 10);
    expect(all).toHaveLength(50);
    expect(binTile({ x0: 0, y0: 0, x1: 1000, y1: 1000 }, objects, 10, [3, 7])).toEqual([3, 7]);
  });
});

describe('binTileTypes', () => {
  it('drops objects that are never the nearest in the tile, and the field stays exactly the same', () => {
    const rnd = random(11);
    const at = () => new Vector2(rnd() * 1000, rnd() * 1000);
    const round = circles(600, 12, 1000, 25);
    const hexagons = Array.from({ length: 200 }, () => new Hexagon(at(), 5 + rnd() * 20));
    const capsules = Array.from({ length: 100 }, () => {
      const a = at();
      return new Capsule(a, a.clone().add(new Vector2(rnd() * 60 - 30, rnd() * 60 - 30)), 2 + rnd() * 8);
    });
    const objects: Shape[][] = [round, hexagons, capsules];
    const clamp = 120;
    let loose = 0;
    let tight = 0;
    // Small tiles, as the planner makes of crowded ones.
    for (const tile of gridTiles({ x0: 0, y0: 0, x1: 1000, y1: 1000 }, 32, 32)) {
      const lists = binTileTypes(tile, objects, clamp, [false, false, false]);
      for (const list of objects) loose += binTile(tile, list, clamp).length;
      tight += lists.reduce((a, l) => a + l.length, 0);
      const kept = lists.flatMap((l, t) => l.map((i) => objects[t]![i]!));
      const all = objects.flat();
      for (const p of samplePoints(tile, 4))
        expect(fieldAt(p, kept, clamp)).toBeCloseTo(fieldAt(p, all, clamp), 9);
    }
    // Crowded: far fewer objects per tile than clamp binning keeps.
    expect(tight).toBeLessThan(loose / 2);
  });

  it('only clamp-bins inverted types, and keeps everything when no type gives an upper bound', () => {
    const objects = circles(300, 13, 1000, 25);
    const tile = { x0: 0, y0: 0, x1: 125, y1: 125 };
    const asInverted = binTileTypes(tile, [objects], 120, [true])[0]!;
    const kept = new Set(asInverted);
    objects.forEach((c, i) => {
      if (!kept.has(i)) expect(minDistanceIn(tile, c)).toBeGreaterThanOrEqual(120 - 1e-9);
    });
    // Not tightened: the same objects as a union type would keep fewer.
    expect(binTileTypes(tile, [objects], 120, [false])[0]!.length).toBeLessThan(asInverted.length);
    const noUpper = objects.map((c) => ({ lowerBound: (p: Vector2) => c.lowerBound(p) }));
    expect(binTileTypes(tile, [noUpper], 120, [false])[0]).toEqual(binTile(tile, objects, 120));
  });
});

describe('planTile', () => {
  it('splits over-full tiles and never drops an object', () => {
    // 300 circles packed into a small corner overflow the largest step (8).
    const objects = circles(300, 9, 100, 3);
    const clamp = 5;
    const tile = { x0: 0, y0: 0, x1: 400, y1: 400 };
    const leaves = planTile(tile, {
      objects: [objects],
      clamp,
      steps: [[0, 1, 2, 4, 8]],
      maxSplits: 3,
      minTileSize: 1,
    });
    expect(leaves.length).toBeGreaterThan(1);
    expect(Math.max(...leaves.map((l) => l.depth))).toBeLessThanOrEqual(3);
    const area = leaves.reduce((a, l) => a + (l.tile.x1 - l.tile.x0) * (l.tile.y1 - l.tile.y0), 0);
    expect(area).toBeCloseTo(400 * 400, 6);
    for (const leaf of leaves) {
      // Every object that shapes the field in the leaf is kept.
      const kept = leaf.lists[0]!.map((i) => objects[i]!);
      for (const p of samplePoints(leaf.tile, 8))
        expect(fieldAt(p, kept, clamp)).toBeCloseTo(fieldAt(p, objects, clamp), 9);
      if (leaf.counts[0]! > 8) expect(leaf.ideal).toBeUndefined();
      else expect(leaf.ideal![0]).toBeGreaterThanOrEqual(leaf.counts[0]!);
    }
  });

  it('splits crowded tiles (adaptive tiles) down to maxSplits, fewer objects per leaf', () => {
    const objects = circles(200, 4, 1000, 20);
    const tile = { x0: 0, y0: 0, x1: 1000, y1: 1000 };
    const input = {
      objects: [objects],
      clamp: 20,
      steps: [[0, 1, 2, 4, 8, 16, 32, 64, 256]],
      maxSplits: 2,
      minTileSize: 1,
    };
    const whole = planTile(tile, input);
    const adaptive = planTile(tile, { ...input, splitAbove: 16 });
    expect(whole).toHaveLength(1);
    expect(adaptive.length).toBeGreaterThan(4);
    const mean = (ls: typeof adaptive) => ls.reduce((a, l) => a + l.counts[0]!, 0) / ls.length;
    expect(mean(adaptive)).toBeLessThan(mean(whole) / 4);
    for (const leaf of adaptive) if (leaf.depth < 2) expect(leaf.counts[0]).toBeLessThanOrEqual(16);
  });

  it('does not split a tile that fits', () => {
    const objects = circles(3, 2);
    const leaves = planTile(
      { x0: 0, y0: 0, x1: 1000, y1: 1000 },
      { objects: [objects], clamp: 10, steps: [[0, 1, 2, 4]], maxSplits: 3, minTileSize: 1 },
    );
    expect(leaves).toHaveLength(1);
    expect(leaves[0]!.ideal).toEqual([4]);
  });
});
