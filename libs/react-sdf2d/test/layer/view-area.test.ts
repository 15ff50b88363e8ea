import { Vector2 } from 'three';
import { describe, expect, test } from 'vitest';
import { resolveViewArea, type SdfViewArea, sameView } from '../../src/layer/view-area.js';

function resolve(view: SdfViewArea | undefined, width = 400, height = 200) {
  const bottomLeft = new Vector2(NaN, NaN);
  const size = new Vector2(NaN, NaN);
  resolveViewArea(view, width, height, bottomLeft, size);
  return { bottomLeft: bottomLeft.toArray(), size: size.toArray() };
}

describe('resolveViewArea', () => {
  test('defaults to one world unit per CSS pixel from the origin', () => {
    expect(resolve(undefined)).toEqual({ bottomLeft: [0, 0], size: [400, 200] });
  });

  test('explicit rectangles are taken as given', () => {
    expect(resolve({ bottomLeft: [10, 20], size: [30, 40] })).toEqual({
      bottomLeft: [10, 20],
      size: [30, 40],
    });
    expect(resolve({ center: { x: 0, y: 0 }, size: [30, 40] })).toEqual({
      bottomLeft: [-15, -20],
      size: [30, 40],
    });
  });

  test('one fixed extent follows the aspect ratio', () => {
    expect(resolve({ center: [0, 0], width: 100 })).toEqual({ bottomLeft: [-50, -25], size: [100, 50] });
    expect(resolve({ center: [0, 0], height: 100 })).toEqual({ bottomLeft: [-100, -50], size: [200, 100] });
  });

  test('a fixed area keeps the area whatever the window shape', () => {
    for (const [w, h] of [
      [400, 200],
      [200, 400],
      [300, 300],
    ] as const) {
      const { size } = resolve({ center: [0, 0], area: 1920 * 1080 * 4 }, w, h);
      expect(size[0]! * size[1]!).toBeCloseTo(1920 * 1080 * 4, 3);
      expect(size[0]! / size[1]!).toBeCloseTo(w / h, 6);
    }
  });

  test('pixelSize scales CSS pixels, around an optional centre', () => {
    expect(resolve({ pixelSize: 2 })).toEqual({ bottomLeft: [0, 0], size: [800, 400] });
    expect(resolve({ center: [0, 0], pixelSize: 0.5 })).toEqual({
      bottomLeft: [-100, -50],
      size: [200, 100],
    });
  });
});

test('sameView compares view areas by value (inline objects at every render are equal)', () => {
  expect(sameView({ center: [0, 0], height: 10 }, { center: [0, 0], height: 10 })).toBe(true);
  expect(sameView({ center: { x: 1, y: 2 }, area: 5 }, { center: { x: 1, y: 2 }, area: 5 })).toBe(true);
  expect(sameView({ center: [0, 0], height: 10 }, { center: [0, 1], height: 10 })).toBe(false);
  expect(sameView({ center: [0, 0], height: 10 }, { center: [0, 0], width: 10 })).toBe(false);
  expect(sameView(undefined, { pixelSize: 1 })).toBe(false);
  expect(sameView(undefined, undefined)).toBe(true);
});
