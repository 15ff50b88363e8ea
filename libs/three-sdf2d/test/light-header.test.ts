import { Color, Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { ViewTransform } from '../src/coordinates.js';
import { builtinLightTypes } from '../src/lights/builtin.js';
import { LightBuffer } from '../src/lights/light-buffer.js';
import { CircleLight } from '../src/lights/point-lights.js';
import { falloffOrRange, falloffReach, LightReach, ReachWindow } from '../src/lights/reach.js';

const settings = {
  lightCutoffDistance: 400,
  tileMultiplier: 4,
  lightBinning: true,
  lightTileSplitThreshold: 16,
  maxLightTileSplits: 2,
};

function view(): ViewTransform {
  const v = new ViewTransform();
  v.bottomLeft.set(0, 0);
  v.size.set(400, 300);
  v.displaySize.set(400, 300);
  return v;
}

describe('falloffOrRange', () => {
  const color = new Color(1, 0.5, 0.25);
  const auto = falloffReach(color, 200);

  it('takes the range when it is set and nearer than the falloff reach', () => {
    const out = new LightReach();
    falloffOrRange({ color, intensity: 200, range: auto / 2 }, out);
    expect(out.radius).toBe(auto / 2);
    expect(out.window).toBe(ReachWindow.Range);
  });

  it('keeps the falloff reach when the range is unset (0) or farther than it', () => {
    for (const range of [0, auto * 2]) {
      const out = new LightReach();
      falloffOrRange({ color, intensity: 200, range }, out);
      expect(out.radius).toBeCloseTo(auto, 9);
      expect(out.window).toBe(ReachWindow.Falloff);
    }
  });

  it('follows the intensity: the reach grows with it', () => {
    const a = new LightReach();
    const b = new LightReach();
    falloffOrRange({ color, intensity: 100, range: 0 }, a);
    falloffOrRange({ color, intensity: 400, range: 0 }, b);
    expect(b.radius).toBeGreaterThan(a.radius * 2);
  });
});

describe('light buffer header', () => {
  const circle = builtinLightTypes.findIndex((t) => t.name === 'circleLight');

  it('packs type + fade / 2, height, reach radius and the shadow / window flags', () => {
    const buffer = new LightBuffer(builtinLightTypes);
    const inside = new CircleLight(new Vector2(100, 100), new Color(1, 1, 1), 50);
    inside.range = 30;
    inside.height = 12;
    // 300 units right of the view: in the fade band (cutoff 400 starts fading at 200 away).
    const fading = new CircleLight(new Vector2(700, 150), new Color(1, 1, 1), 5000);
    fading.castShadows = false;
    buffer.update([inside, fading], view(), settings);
    expect(buffer.drawn).toBe(2);
    const d = buffer.data.image.data as Float32Array;
    const s = buffer.stride * 4;
    expect(d[0]).toBe(circle + 0.5); // fade 1
    expect(d[1]).toBe(12);
    expect(d[2]).toBe(30);
    expect(d[3]).toBe(1 | (ReachWindow.Range << 1));
    const fade = 2 * (d[s]! - circle);
    expect(fade).toBeGreaterThan(0);
    expect(fade).toBeLessThan(1);
    expect(Math.floor(d[s]!)).toBe(circle);
    expect(d[s + 1]).toBe(0);
    expect(d[s + 2]).toBeCloseTo(falloffReach(fading.color, 5000), 3);
    expect(d[s + 3]).toBe(0 | (ReachWindow.Falloff << 1));
  });

  it('culls a light beyond the cutoff and one whose range misses the view', () => {
    const buffer = new LightBuffer(builtinLightTypes);
    const far = new CircleLight(new Vector2(1000, 150), new Color(1, 1, 1), 50);
    const short = new CircleLight(new Vector2(-50, 150), new Color(1, 1, 1), 5000);
    short.range = 20;
    buffer.update([far, short], view(), settings);
    expect(buffer.drawn).toBe(0);
    expect(buffer.culled).toBe(2);
  });
});
