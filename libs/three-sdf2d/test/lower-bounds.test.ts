// Every built-in shape's CPU lower bound must never exceed its true signed distance.
// The truth comes from independent CPU implementations of each distance function.
import { Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { RotatedRectangle, RoundedBox } from '../src/drawables/boxes.js';
import {
  Circle,
  ColorfulCircle,
  Hexagon,
  META_CIRCLE_SMOOTHING,
  MetaCircle,
} from '../src/drawables/circles.js';
import { NoisyPolygon, Polygon } from '../src/drawables/polygons.js';
import { Capsule, Droplet, InvertedTunnel } from '../src/drawables/segments.js';
import type { Shape } from '../src/drawables/shape.js';
import { seededRandom } from './random.js';

const rnd = seededRandom(42);
const point = (spread = 400) => new Vector2((rnd() - 0.5) * spread, (rnd() - 0.5) * spread);

function segment(p: Vector2, a: Vector2, b: Vector2): number {
  const e = b.clone().sub(a);
  const t = Math.min(1, Math.max(0, p.clone().sub(a).dot(e) / Math.max(e.lengthSq(), 1e-12)));
  return p.distanceTo(a.clone().addScaledVector(e, t));
}

function box(p: Vector2, center: Vector2, half: Vector2, rotation: number): number {
  const q = p.clone().sub(center).rotateAround(new Vector2(), -rotation);
  const dx = Math.abs(q.x) - half.x;
  const dy = Math.abs(q.y) - half.y;
  return Math.hypot(Math.max(dx, 0), Math.max(dy, 0)) + Math.min(Math.max(dx, dy), 0);
}

/** Signed distance to a simple polygon: boundary distance, negative inside (even–odd rule). */
function polygon(p: Vector2, v: Vector2[]): number {
  let d = Number.POSITIVE_INFINITY;
  let inside = false;
  for (let i = 0, j = v.length - 1; i < v.length; j = i++) {
    const a = v[i]!;
    const b = v[j]!;
    d = Math.min(d, segment(p, a, b));
    if (a.y > p.y !== b.y > p.y && p.x < ((b.x - a.x) * (p.y - a.y)) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside ? -d : d;
}

/** Convex hull of two circles: inside if within either circle or the tangent trapezoid. */
function tapered(p: Vector2, a: Vector2, b: Vector2, ra: number, rb: number): number {
  // Exact via sampling the swept circles densely: min over t of |p - c(t)| - r(t) is the distance for
  // points outside (the hull is the union of the swept discs); dense sampling gives an upper bound
  // of the truth within the sampling step, which is what a lower-bound test needs.
  let d = Number.POSITIVE_INFINITY;
  for (let i = 0; i <= 2000; i++) {
    const t = i / 2000;
    const c = a.clone().lerp(b, t);
    d = Math.min(d, p.distanceTo(c) - (ra + (rb - ra) * t));
  }
  return d;
}

function hexagon(p: Vector2, center: Vector2, radius: number): number {
  // Flat-topped regular hexagon as a polygon with corners at angles k·60°.
  const q = p.clone().sub(center);
  const vertices = Array.from({ length: 6 }, (_, i) =>
    new Vector2(Math.cos((i * Math.PI) / 3), Math.sin((i * Math.PI) / 3)).multiplyScalar(radius),
  );
  return polygon(q, vertices);
}

/** True signed distances of the built-in shapes, shared by the lower- and upper-bound tests. */
const truth = {
  circle: (s: Shape, p: Vector2) => p.distanceTo((s as Circle).center) - (s as Circle).radius,
  hexagon: (s: Shape, p: Vector2) => hexagon(p, (s as Hexagon).center, (s as Hexagon).radius),
  rectangle: (s: Shape, p: Vector2) => {
    const b = s as RotatedRectangle;
    return box(p, b.center, b.size.clone().multiplyScalar(0.5), b.rotation);
  },
  roundedBox: (s: Shape, p: Vector2) => {
    const b = s as RoundedBox;
    const rr = Math.min(b.cornerRadius, 0.5 * Math.min(b.size.x, b.size.y));
    return box(p, b.center, b.size.clone().multiplyScalar(0.5).subScalar(rr), b.rotation) - rr;
  },
  capsule: (s: Shape, p: Vector2) =>
    segment(p, (s as Capsule).from, (s as Capsule).to) - (s as Capsule).radius,
  droplet: (s: Shape, p: Vector2) => {
    const d = s as Droplet;
    return tapered(p, d.from, d.to, d.fromRadius, d.toRadius);
  },
};

function check(make: () => Shape, truth: (s: Shape, p: Vector2) => number, n = 60) {
  for (let k = 0; k < n; k++) {
    const s = make();
    for (let i = 0; i < 50; i++) {
      const p = point();
      expect(s.lowerBound(p)).toBeLessThanOrEqual(truth(s, p) + 1e-3);
    }
  }
}

const r = (min: number, max: number) => min + rnd() * (max - min);

describe('lower bounds never exceed the true distance', () => {
  it('Circle / ColorfulCircle', () => {
    check(() => new Circle(point(200), r(1, 80)), truth.circle);
    const c = new ColorfulCircle(new Vector2(3, 4), 5, 2);
    expect(c.lowerBound(new Vector2(3, 4))).toBe(-5);
    expect(c.paletteIndex).toBe(2);
  });

  it('MetaCircle (also below the smooth union of up to 256 members)', () => {
    for (let k = 0; k < 20; k++) {
      const members = Array.from(
        { length: 1 + Math.floor(rnd() * 255) },
        () => new MetaCircle(point(200), r(1, 30)),
      );
      for (let i = 0; i < 30; i++) {
        const p = point();
        const ds = members.map((m) => p.distanceTo(m.center) - m.radius);
        const k2 = META_CIRCLE_SMOOTHING;
        const smooth = -k2 * Math.log2(ds.reduce((a, d) => a + 2 ** (-d / k2), 0));
        const lowest = Math.min(...members.map((m) => m.lowerBound(p)));
        expect(lowest).toBeLessThanOrEqual(smooth + 1e-6);
        members.forEach((m, j) => {
          expect(m.lowerBound(p)).toBeLessThanOrEqual(ds[j]!);
        });
      }
    }
  });

  it('Hexagon', () => {
    check(() => new Hexagon(point(200), r(1, 80)), truth.hexagon);
  });

  it('RotatedRectangle and RoundedBox', () => {
    check(
      () => new RotatedRectangle(point(200), new Vector2(r(1, 100), r(1, 100)), r(0, 6)),
      truth.rectangle,
    );
    check(
      () => new RoundedBox(point(200), new Vector2(r(10, 100), r(10, 100)), r(0, 5), r(0, 6)),
      truth.roundedBox,
    );
  });

  it('Capsule, Droplet and InvertedTunnel', () => {
    check(() => new Capsule(point(200), point(200), r(1, 40)), truth.capsule);
    check(() => new Droplet(point(200), point(200), r(1, 40), r(1, 40)), truth.droplet, 20);
    check(
      () => new InvertedTunnel(point(200), point(200), r(5, 40), r(5, 40), { noiseAmplitude: r(0, 10) }),
      // The noise moves the wall by at most ±amplitude.
      (s, p) => {
        const t = s as InvertedTunnel;
        return tapered(p, t.from, t.to, t.fromRadius, t.toRadius) - t.noiseAmplitude;
      },
      20,
    );
  });

  it('Polygon and NoisyPolygon (convex and concave)', () => {
    const star = (n: number) => {
      const c = point(200);
      return Array.from({ length: n }, (_, i) => {
        const a = (i / n) * Math.PI * 2;
        const rad = i % 2 === 0 ? r(20, 80) : r(5, 40);
        return new Vector2(c.x + Math.cos(a) * rad, c.y + Math.sin(a) * rad);
      });
    };
    check(
      () => new Polygon(star(3 + Math.floor(rnd() * 10))),
      (s, p) => polygon(p, (s as Polygon).vertices),
    );
    check(
      () => new NoisyPolygon(star(7), { noiseAmplitude: r(0, 15) }),
      (s, p) =>
        polygon(p, (s as unknown as NoisyPolygon).vertices) - (s as unknown as NoisyPolygon).noiseAmplitude,
    );
  });
});

function checkUpper(make: () => Shape, truth: (s: Shape, p: Vector2) => number, n = 60) {
  for (let k = 0; k < n; k++) {
    const s = make();
    for (let i = 0; i < 50; i++) {
      const p = point();
      expect(s.upperBound(p)).toBeGreaterThanOrEqual(truth(s, p) - 1e-3);
    }
  }
}

describe('upper bounds are never below the true distance', () => {
  it('Circle, Hexagon, boxes, Capsule and Droplet', () => {
    checkUpper(() => new Circle(point(200), r(1, 80)), truth.circle);
    checkUpper(() => new Hexagon(point(200), r(1, 80)), truth.hexagon);
    checkUpper(
      () => new RotatedRectangle(point(200), new Vector2(r(1, 100), r(1, 100)), r(0, 6)),
      truth.rectangle,
    );
    checkUpper(
      () => new RoundedBox(point(200), new Vector2(r(10, 100), r(10, 100)), r(0, 50), r(0, 6)),
      truth.roundedBox,
    );
    checkUpper(() => new Capsule(point(200), point(200), r(1, 40)), truth.capsule);
    checkUpper(() => new Droplet(point(200), point(200), r(1, 40), r(1, 40)), truth.droplet, 20);
  });

  it('MetaCircle members are above the smooth union of their group', () => {
    for (let k = 0; k < 20; k++) {
      const members = Array.from(
        { length: 1 + Math.floor(rnd() * 60) },
        () => new MetaCircle(point(200), r(1, 30)),
      );
      for (let i = 0; i < 30; i++) {
        const p = point();
        const k2 = META_CIRCLE_SMOOTHING;
        const smooth =
          -k2 * Math.log2(members.reduce((a, m) => a + 2 ** (-(p.distanceTo(m.center) - m.radius) / k2), 0));
        for (const m of members) expect(m.upperBound(p)).toBeGreaterThanOrEqual(smooth - 1e-6);
      }
    }
  });

  it('types without one report Infinity (culled by the clamp distance only)', () => {
    const square = [new Vector2(0, 0), new Vector2(10, 0), new Vector2(10, 10), new Vector2(0, 10)];
    expect(new Polygon(square).upperBound(new Vector2(50, 50))).toBe(Number.POSITIVE_INFINITY);
  });
});
