import { describe, expect, test } from 'vitest';
import {
  aabbOf,
  capsuleSdf,
  circleSdf,
  createPlanetShape,
  planetNoise,
  planetOutline,
  planetSdf,
  polygonSdf,
  sdfNormal,
} from '../src/sdf/index.js';
import { Rng } from '../src/sim/prng.js';

const square = [-1, -1, 1, -1, 1, 1, -1, 1];

describe('primitives', () => {
  test('circle distance is signed', () => {
    expect(circleSdf(3, 4, 0, 0, 2)).toBeCloseTo(3);
    expect(circleSdf(0, 0, 0, 0, 2)).toBeCloseTo(-2);
  });

  test('capsule measures to the segment', () => {
    expect(capsuleSdf(0, 3, -5, 0, 5, 0, 1)).toBeCloseTo(2);
    expect(capsuleSdf(8, 0, -5, 0, 5, 0, 1)).toBeCloseTo(2);
    expect(capsuleSdf(0, 0, -5, 0, 5, 0, 1)).toBeCloseTo(-1);
  });

  test('polygon distance: outside, inside, corner, both windings', () => {
    expect(polygonSdf(3, 0, square)).toBeCloseTo(2);
    expect(polygonSdf(0, 0, square)).toBeCloseTo(-1);
    expect(polygonSdf(0.5, 0, square)).toBeCloseTo(-0.5);
    expect(polygonSdf(2, 2, square)).toBeCloseTo(Math.SQRT2);
    const clockwise = [-1, 1, 1, 1, 1, -1, -1, -1];
    expect(polygonSdf(0, 0, clockwise)).toBeCloseTo(-1);
    expect(polygonSdf(0, 5, clockwise)).toBeCloseTo(4);
  });

  test('central-difference normal points away from the surface', () => {
    const n = { x: 0, y: 0 };
    sdfNormal((x, y) => polygonSdf(x, y, square), 3, 0.2, 1e-3, n);
    expect(n.x).toBeCloseTo(1);
    expect(n.y).toBeCloseTo(0);
    sdfNormal((x, y) => circleSdf(x, y, 0, 0, 1), 0, -4, 1e-3, n);
    expect(n.y).toBeCloseTo(-1);
  });

  test('bounding box of interleaved points', () => {
    expect(aabbOf(square, 1)).toEqual({ minX: -2, minY: -2, maxX: 2, maxY: 2 });
  });
});

describe('planet shape', () => {
  const make = (seed: number) => {
    const rng = new Rng(seed);
    return createPlanetShape(100, -50, 500, () => rng.next());
  };

  test('a noisy 7-gon whose vertices average the radius, deterministic per seed', () => {
    const a = make(3);
    expect(a.vertices).toHaveLength(7);
    const mean = a.vertices.reduce((s, v) => s + Math.hypot(v.x - 100, v.y + 50), 0) / 7;
    expect(mean).toBeCloseTo(500);
    expect(make(3)).toEqual(a);
    expect(make(4).vertices).not.toEqual(a.vertices);
  });

  test('outline points lie on the zero level set and inside the bounds', () => {
    const p = make(9);
    for (const v of planetOutline(p, 256)) {
      expect(Math.abs(planetSdf(p, v.x, v.y))).toBeLessThan(0.01);
      expect(v.x).toBeGreaterThanOrEqual(p.bbox.minX);
      expect(v.x).toBeLessThanOrEqual(p.bbox.maxX);
      expect(v.y).toBeGreaterThanOrEqual(p.bbox.minY);
      expect(v.y).toBeLessThanOrEqual(p.bbox.maxY);
    }
  });

  test('sdf = polygon minus noise near the shape; a lower bound far away', () => {
    const p = make(5);
    const x = 100 + 520;
    const y = -50;
    const theta = Math.atan2(y + 50, x - 100);
    expect(planetSdf(p, x, y)).toBeCloseTo(polygonSdf(x, y, p.xy) - planetNoise(p.noise, theta));
    expect(planetSdf(p, 100, -50)).toBeLessThan(-300);
    const far = planetSdf(p, 5000, 0);
    expect(far).toBeLessThanOrEqual(polygonSdf(5000, 0, p.xy) + p.noise.amplitude);
    expect(far).toBeGreaterThan(3000);
  });
});
