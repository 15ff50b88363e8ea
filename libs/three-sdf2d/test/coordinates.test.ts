import { Color, Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { ViewTransform } from '../src/coordinates.js';
import { Circle, circleDescriptor } from '../src/drawables/circles.js';
import { distanceToRect, lightFade } from '../src/lights/fade.js';
import { packProperties, packShapeColor } from '../src/pack.js';
import { seededRandom } from './random.js';

function view(x: number, y: number, w: number, h: number, dw: number, dh: number) {
  const v = new ViewTransform();
  v.bottomLeft.set(x, y);
  v.size.set(w, h);
  v.displaySize.set(dw, dh);
  return v;
}

describe('ViewTransform', () => {
  it('maps display corners (top-left origin) to world corners (y-up)', () => {
    const v = view(100, 50, 400, 200, 800, 400);
    expect(v.displayToWorld(new Vector2(0, 0))).toEqual(new Vector2(100, 250));
    expect(v.displayToWorld(new Vector2(800, 400))).toEqual(new Vector2(500, 50));
    expect(v.displayToWorld(new Vector2(400, 200))).toEqual(new Vector2(300, 150));
    expect(v.worldToDisplay(new Vector2(100, 50))).toEqual(new Vector2(0, 400));
    expect(v.center()).toEqual(new Vector2(300, 150));
  });

  it('round-trips display ↔ world', () => {
    const v = view(-3.5, 1e6, 1920 * 2, 1080 * 2, 1280, 720);
    const rnd = seededRandom(7);
    for (let i = 0; i < 100; i++) {
      const d = new Vector2(rnd() * 1280, rnd() * 720);
      const back = v.worldToDisplay(v.displayToWorld(d));
      expect(back.x).toBeCloseTo(d.x, 6);
      expect(back.y).toBeCloseTo(d.y, 6);
    }
  });

  it('moves positions into view space in float64 before they become float32', () => {
    const v = view(1e6, 1e6, 320, 200, 320, 200);
    const c = new Circle(new Vector2(1e6 + 160.25, 1e6 + 100.125), 7.5, { color: new Color(1, 0, 0) });
    const out = new Float32Array(8);
    packShapeColor(c, out, 0);
    packProperties(circleDescriptor.layout, c, v, out, 0);
    // Exactly representable: no precision lost at 1e6 from the origin.
    expect([...out.slice(4, 7)]).toEqual([0.25, 0.125, 7.5]);
    // Red as a 24-bit integer (255 + 256·0 + 65536·0), opacity 1, no relief, infinite height.
    expect([...out.slice(0, 4)]).toEqual([255, 1, 0, -1]);
    // A float32 of the raw world position would be off by ~0.01; view space is off by ~1e-6.
    c.center.set(1e6 + 160.01, 1e6);
    packProperties(circleDescriptor.layout, c, v, out, 0);
    expect(Math.abs(Math.fround(1e6 + 160.01) - 1e6 - 160.01)).toBeGreaterThan(0.005);
    expect(Math.abs(out[4]! - 0.01)).toBeLessThan(1e-6);
    expect(v.worldToView(new Vector2(1e6, 1e6 + 200))).toEqual(new Vector2(-160, 100));
  });

  it('packs palette colours as (index, -1, relief, height)', () => {
    const out = new Float32Array(4);
    expect(packShapeColor(new Circle(new Vector2(), 1, { paletteIndex: 7 }), out, 0)).toBe(0);
    expect([...out]).toEqual([7, -1, 0, -1]);
  });

  it('packs RGB as one 24-bit integer and the relief width beside it', () => {
    const out = new Float32Array(4);
    const c = new Circle(new Vector2(), 12, { color: new Color(1, 0.5, 0.2), opacity: 0.5, relief: 'dome' });
    expect(packShapeColor(c, out, 0)).toBe(1);
    expect([...out]).toEqual([255 + 256 * 128 + 65536 * 51, 0.5, 12, -1]);
    c.relief = { kind: 'bevel', width: 3 };
    packShapeColor(c, out, 0);
    expect(out[2]).toBe(3);
  });

  it('packs the occluder height in the fourth component (-1: infinite) and rejects bad ones', () => {
    const out = new Float32Array(4);
    const c = new Circle(new Vector2(), 1, { height: 25 });
    expect(packShapeColor(c, out, 0)).toBe(2);
    expect(out[3]).toBe(25);
    c.height = Number.POSITIVE_INFINITY;
    expect(packShapeColor(c, out, 0)).toBe(0);
    expect(out[3]).toBe(-1);
    c.height = -1;
    expect(() => packShapeColor(c, out, 0)).toThrow(/height must be ≥ 0 or Infinity/);
  });
});

describe('light culling helpers', () => {
  it('measures distance to the view and fades toward the cut-off', () => {
    expect(distanceToRect(5, 5, 0, 0, 10, 10)).toBe(0);
    expect(distanceToRect(13, 14, 0, 0, 10, 10)).toBe(5);
    expect(lightFade(0, 400)).toBe(1);
    expect(lightFade(200, 400)).toBe(1);
    expect(lightFade(300, 400)).toBeCloseTo(0.5, 6);
    expect(lightFade(400, 400)).toBe(0);
    expect(lightFade(1000, 400)).toBe(0);
  });
});
