import { Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { centroidDepth } from '../src/drawables/polygons.js';
import { RELIEF_CLAMP_DOME, reliefWidth } from '../src/drawables/relief.js';
import { Capsule, Circle, Hexagon, Polygon, RotatedRectangle } from '../src/index.js';

describe('relief', () => {
  it('is none by default and maps to the profile width the distance pass receives', () => {
    expect(new Circle().relief).toBe('none');
    expect(reliefWidth('none', 10)).toBe(0);
    expect(reliefWidth('dome', 10)).toBe(10);
    expect(reliefWidth('dome', -1)).toBe(RELIEF_CLAMP_DOME);
    expect(reliefWidth({ kind: 'dome', size: 7 }, 10)).toBe(7);
    expect(reliefWidth({ kind: 'bevel', width: 4 }, 10)).toBe(4);
  });

  it('rejects malformed reliefs with a clear error', () => {
    expect(() => reliefWidth({ kind: 'bevel', width: 0 }, 1)).toThrow(
      /bevel width must be a positive number/,
    );
    expect(() => reliefWidth({ kind: 'bevel', width: Number.NaN }, 1)).toThrow(/positive/);
    expect(() => reliefWidth({ kind: 'dome', size: -2 }, 1)).toThrow(/dome size/);
    expect(() => reliefWidth('flat' as never, 1)).toThrow(/unknown relief "flat"/);
  });

  it('knows the inner radius of the built-in shapes (a dome rises to it)', () => {
    const inner = (s: { descriptor: { innerRadius(s: never): number } }) =>
      s.descriptor.innerRadius(s as never);
    expect(inner(new Circle(new Vector2(), 9))).toBe(9);
    expect(inner(new Hexagon(new Vector2(), 10))).toBeCloseTo(8.66, 2);
    expect(inner(new RotatedRectangle(new Vector2(), new Vector2(30, 10)))).toBe(5);
    expect(inner(new Capsule(new Vector2(), new Vector2(50, 0), 6))).toBe(6);
    const square = [new Vector2(0, 0), new Vector2(10, 0), new Vector2(10, 10), new Vector2(0, 10)];
    expect(inner(new Polygon(square))).toBeCloseTo(5, 6);
    // A C shape whose vertex centroid lies in its notch: unknown (the dome uses the clamp).
    const c = [
      new Vector2(0, 0),
      new Vector2(30, 0),
      new Vector2(30, 2),
      new Vector2(2, 2),
      new Vector2(2, 28),
      new Vector2(30, 28),
      new Vector2(30, 30),
      new Vector2(0, 30),
    ];
    expect(centroidDepth(c)).toBe(-1);
  });
});
