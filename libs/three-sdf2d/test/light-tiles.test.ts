import { Color, Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { LightTiles } from '../src/lights/light-tiles.js';
import { falloffReach, INVISIBLE_LEVEL, LightReach } from '../src/lights/reach.js';
import { type Rect, reachMeetsRect, segmentRectDistance } from '../src/lights/reach-tests.js';

/** Whether a point lies in the reach (the definition the exact tests must agree with). */
function inReach(r: LightReach, x: number, y: number): boolean {
  if (r.kind === 'none') return false;
  if (r.kind === 'everywhere') return true;
  if (r.kind === 'capsule')
    return segmentRectDistance(r.x, r.y, r.x2, r.y2, { x0: x, y0: y, x1: x, y1: y }) < r.radius;
  const d = Math.hypot(x - r.x, y - r.y);
  if (d >= r.radius) return false;
  if (r.kind === 'circle' || d === 0) return true;
  const cos = ((x - r.x) * r.dx + (y - r.y) * r.dy) / d;
  return Math.acos(Math.min(1, Math.max(-1, cos))) <= r.halfAngle;
}

/** Dense sample: does any sample point of the rectangle lie in the reach? */
function sampledMeets(r: LightReach, rect: Rect, n = 40): boolean {
  for (let i = 0; i <= n; i++)
    for (let j = 0; j <= n; j++)
      if (inReach(r, rect.x0 + ((rect.x1 - rect.x0) * i) / n, rect.y0 + ((rect.y1 - rect.y0) * j) / n))
        return true;
  return false;
}

/** A lattice of reaches of every kind, sizes and angles (deterministic, no PRNG needed). */
function reaches(): LightReach[] {
  const out: LightReach[] = [];
  let k = 0;
  for (let x = -40; x <= 1040; x += 90) {
    for (let y = -40; y <= 1040; y += 110) {
      k++;
      const c = new Vector2(x, y);
      const radius = 20 + ((k * 37) % 180);
      const angle = (k * 0.7) % (2 * Math.PI);
      const dir = new Vector2(Math.cos(angle), Math.sin(angle));
      const r = new LightReach();
      if (k % 4 === 0) r.circle(c, radius);
      else if (k % 4 === 1) r.cone(c, dir, 0.2 + ((k * 0.31) % 2.8), radius);
      else if (k % 4 === 2) r.capsule(c, c.clone().addScaledVector(dir, 150), radius * 0.3);
      else r.cone(c, dir, 0.45, radius);
      out.push(r);
    }
  }
  return out;
}

describe('reachMeetsRect', () => {
  it('agrees with dense sampling for circles, cones (narrow and wider than π) and capsules', () => {
    const rects: Rect[] = [];
    for (let x = 0; x < 1000; x += 125)
      for (let y = 0; y < 1000; y += 125) rects.push({ x0: x, y0: y, x1: x + 125, y1: y + 125 });
    let meets = 0;
    for (const r of reaches()) {
      for (const rect of rects) {
        const exact = reachMeetsRect(r, rect);
        // Never a false negative; a positive needs a sample point in reach nearby (sampling is coarse).
        if (sampledMeets(r, rect)) expect(exact).toBe(true);
        if (exact) {
          meets++;
          const grown = { x0: rect.x0 - 4, y0: rect.y0 - 4, x1: rect.x1 + 4, y1: rect.y1 + 4 };
          expect(sampledMeets(r, grown, 120)).toBe(true);
        }
      }
    }
    expect(meets).toBeGreaterThan(200);
  });

  it('a cone behind a rectangle misses it even when its circle does not', () => {
    const r = new LightReach().cone(new Vector2(0, 0), new Vector2(-1, 0), 0.3, 500);
    expect(reachMeetsRect(r, { x0: 10, y0: -10, x1: 50, y1: 10 })).toBe(false);
    expect(reachMeetsRect(r, { x0: -50, y0: -10, x1: -10, y1: 10 })).toBe(true);
  });
});

describe('LightTiles', () => {
  const area = { x0: 0, y0: 0, x1: 1000, y1: 1000 };

  it('each finest cell lists exactly the lights whose reach meets its leaf tile, never dropping one', () => {
    const list = reaches();
    const tiles = new LightTiles();
    tiles.build(list, list.length, { area, n: 4, splitAbove: 6, maxSplits: 2 });
    expect(tiles.grid).toBe(16);
    expect(tiles.splitLeaves).toBeGreaterThan(0);
    const cell = 1000 / 16;
    for (let j = 0; j < 16; j++) {
      for (let i = 0; i < 16; i++) {
        const offset = tiles.header[2 * (j * 16 + i)]!;
        const count = tiles.header[2 * (j * 16 + i) + 1]!;
        const run = new Set(Array.from(tiles.list.subarray(offset, offset + count)));
        const rect = { x0: i * cell, y0: j * cell, x1: (i + 1) * cell, y1: (j + 1) * cell };
        list.forEach((r, index) => {
          if (reachMeetsRect(r, rect)) expect(run.has(index), `cell ${i},${j} light ${index}`).toBe(true);
        });
      }
    }
  });

  it('splits only over-full tiles, and an unsplittable crowd keeps every light', () => {
    const everywhere = Array.from({ length: 40 }, () => new LightReach().everywhere());
    const tiles = new LightTiles();
    tiles.build(everywhere, 40, { area, n: 2, splitAbove: 16, maxSplits: 1 });
    expect(tiles.leaves).toBe(16);
    expect(tiles.maxPerTile).toBe(40);
    const sparse = [new LightReach().circle(new Vector2(100, 100), 50)];
    tiles.build(sparse, 1, { area, n: 2, splitAbove: 16, maxSplits: 3 });
    expect(tiles.leaves).toBe(4);
    expect(tiles.header[1]).toBe(1);
    expect(tiles.header[2 * (tiles.grid * tiles.grid - 1) + 1]).toBe(0);
  });

  it('1024 ranged lights over 1920×1080 leave at most 16 per tile', () => {
    const list: LightReach[] = [];
    for (let i = 0; i < 1024; i++) {
      const x = ((i % 32) + 0.5) * (1920 / 32);
      const y = (Math.floor(i / 32) + 0.5) * (1080 / 32);
      list.push(new LightReach().circle(new Vector2(x, y), 40));
    }
    const tiles = new LightTiles();
    tiles.build(list, list.length, {
      area: { x0: 0, y0: 0, x1: 1920, y1: 1080 },
      n: 8,
      splitAbove: 16,
      maxSplits: 3,
    });
    expect(tiles.maxPerTile).toBeLessThanOrEqual(16);
  });
});

describe('falloffReach', () => {
  it('is where the falloff falls to the invisible level', () => {
    const color = new Color(1, 0.5, 0.2);
    const r = falloffReach(color, 200);
    const f = r / 200 + 1;
    expect(1 / (f * f)).toBeCloseTo(INVISIBLE_LEVEL, 8);
    expect(falloffReach(new Color(0, 0, 0), 200)).toBe(0);
  });
});
