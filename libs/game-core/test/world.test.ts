import { describe, expect, test } from 'vitest';
import {
  FIRST_PLANET_SIZE,
  LAMP_MIN_LAMP_DISTANCE,
  LAMP_MIN_SDF,
  PLANET_MIN_LAMP_DISTANCE,
  PLANET_MIN_SDF,
  PLANET_SIZE,
  WORLD_RING_SPACING,
} from '../src/rules/constants.js';
import { planetSdf } from '../src/sdf/planet.js';
import { Rng } from '../src/sim/prng.js';
import { generateWorld, planetsSdf } from '../src/sim/world.js';

describe('prng', () => {
  test('mulberry32 is seeded, uniform-ish and in [0, 1)', () => {
    const a = new Rng(1);
    const b = new Rng(1);
    const values = Array.from({ length: 10000 }, () => a.next());
    expect(values.slice(0, 5)).toEqual(Array.from({ length: 5 }, () => b.next()));
    expect(Math.min(...values)).toBeGreaterThanOrEqual(0);
    expect(Math.max(...values)).toBeLessThan(1);
    const mean = values.reduce((s, v) => s + v, 0) / values.length;
    expect(mean).toBeGreaterThan(0.48);
    expect(mean).toBeLessThan(0.52);
    expect(new Rng(2).next()).not.toBe(new Rng(1).next());
  });
});

describe('world generation', () => {
  for (const seed of [1, 2, 3, 1234567]) {
    test(`seed ${seed} follows the decla.red ring rules`, () => {
      const w = generateWorld(seed, 8000);
      const [first, ...rest] = w.planets;
      expect(first).toBeDefined();
      if (first === undefined) return;
      expect(first.x).toBe(0);
      expect(first.y).toBe(0);
      expect(first.radius * 2).toBeGreaterThanOrEqual(FIRST_PLANET_SIZE[0]);
      expect(first.radius * 2).toBeLessThanOrEqual(FIRST_PLANET_SIZE[1]);
      expect(rest.length).toBeGreaterThan(10);
      expect(w.lamps.length).toBeGreaterThan(5);
      for (const [i, p] of w.planets.entries()) {
        expect(p.vertices).toHaveLength(7);
        expect(p.ownership).toBe(0.5);
        expect(p.owner).toBe(-1);
        if (i === 0) continue;
        expect(p.radius * 2).toBeGreaterThanOrEqual(PLANET_SIZE[0]);
        expect(p.radius * 2).toBeLessThanOrEqual(PLANET_SIZE[1]);
        const ring = Math.hypot(p.x, p.y) / WORLD_RING_SPACING;
        expect(Math.abs(ring - Math.round(ring))).toBeLessThan(1e-6);
        // The SDF of the planets placed before it exceeded 1400 at its centre.
        expect(planetsSdf(w.planets.slice(0, i), i, p.x, p.y)).toBeGreaterThan(PLANET_MIN_SDF);
        // A lamp within 1700 of a planet must have been placed after it (same or outer ring).
        for (const l of w.lamps) {
          if (Math.hypot(l.x - p.x, l.y - p.y) > PLANET_MIN_LAMP_DISTANCE) continue;
          expect(Math.round(Math.hypot(l.x, l.y))).toBeGreaterThanOrEqual(Math.round(Math.hypot(p.x, p.y)));
        }
      }
      for (const l of w.lamps) {
        for (const o of w.lamps)
          if (o !== l) expect(Math.hypot(l.x - o.x, l.y - o.y)).toBeGreaterThan(LAMP_MIN_LAMP_DISTANCE);
        for (const p of w.planets) expect(planetSdf(p, l.x, l.y)).toBeGreaterThan(LAMP_MIN_SDF);
        expect(l.color).toMatch(/^#[0-9a-f]{6}$/);
      }
    });
  }

  test('same seed → same world, another seed → another world', () => {
    const a = generateWorld(77, 8000);
    const b = generateWorld(77, 8000);
    expect(b.planets.map((p) => p.vertices)).toEqual(a.planets.map((p) => p.vertices));
    expect(b.lamps).toEqual(a.lamps);
    expect(generateWorld(78, 8000).planets.map((p) => p.x)).not.toEqual(a.planets.map((p) => p.x));
  });

  test('the spatial index finds exactly the planets whose grown boxes touch the query', () => {
    const w = generateWorld(5, 8000);
    const found = w.planetIndex.query(1000, 1000, 1400, 1400, []);
    const expected = w.planets.filter(
      (p) =>
        p.bbox.minX - 800 <= 1400 &&
        p.bbox.maxX + 800 >= 1000 &&
        p.bbox.minY - 800 <= 1400 &&
        p.bbox.maxY + 800 >= 1000,
    );
    expect(found.map((p) => p.id)).toEqual(expected.map((p) => p.id));
  });
});
