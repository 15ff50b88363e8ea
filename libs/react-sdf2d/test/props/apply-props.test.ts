import { Color, Vector2 } from 'three';
import { describe, expect, test } from 'vitest';
import {
  applyChangedProps,
  applyField,
  copyVector2,
  samePropValue,
  toVector2,
} from '../../src/props/apply-props.js';

class Thing {
  readonly descriptor = 'not a prop';
  center = new Vector2(1, 2);
  color = new Color(1, 1, 1);
  radius = 3;
  visible = true;
  vertices = [new Vector2(), new Vector2()];
}

const none = new Set<string>();

describe('applyField', () => {
  test('copies vectors in place from tuples and {x, y}', () => {
    const thing = new Thing();
    const center = thing.center;
    applyField(thing, 'center', [5, 6]);
    expect(thing.center).toBe(center);
    expect(center.toArray()).toEqual([5, 6]);
    applyField(thing, 'center', { x: -1, y: 0.5 });
    expect(center.toArray()).toEqual([-1, 0.5]);
  });

  test('sets colours in place from any ColorRepresentation', () => {
    const thing = new Thing();
    const color = thing.color;
    applyField(thing, 'color', 0xff0000);
    expect(thing.color).toBe(color);
    expect(color.getHex()).toBe(0xff0000);
    applyField(thing, 'color', new Color(0, 0, 1));
    expect(color.getHex()).toBe(0x0000ff);
  });

  test('copies vertex arrays element-wise and refuses a length change', () => {
    const thing = new Thing();
    const first = thing.vertices[0];
    expect(applyField(thing, 'vertices', [[1, 1], { x: 2, y: 2 }])).toBe(true);
    expect(thing.vertices[0]).toBe(first);
    expect(thing.vertices.map((v) => v.toArray())).toEqual([
      [1, 1],
      [2, 2],
    ]);
    expect(applyField(thing, 'vertices', [[1, 1]])).toBe(false);
  });

  test('rejects a non-vector for a vector field with a package-named error', () => {
    expect(() => applyField(new Thing(), 'center', 3)).toThrow(/react-sdf2d: prop "center"/);
  });
});

describe('applyChangedProps', () => {
  test('writes only changed props, leaving ref-animated fields alone', () => {
    const thing = new Thing();
    const previous: Record<string, unknown> = {};
    const center = [10, 10] as const;
    expect(applyChangedProps(thing, { center, radius: 4 }, previous, none)).toBe(2);
    thing.center.x = 99; // an animation moved it through a ref
    expect(applyChangedProps(thing, { center, radius: 5 }, previous, none)).toBe(1);
    expect(thing.center.x).toBe(99);
    expect(thing.radius).toBe(5);
  });

  test('skips undefined values and listed keys; unknown fields throw', () => {
    const thing = new Thing();
    expect(applyChangedProps(thing, { radius: undefined, ref: 1 }, {}, new Set(['ref']))).toBe(0);
    expect(thing.radius).toBe(3);
    expect(() => applyChangedProps(thing, { bogus: 1 }, {}, none)).toThrow(/Thing has no field "bogus"/);
  });

  test('reports −1 when a field cannot be updated in place', () => {
    expect(applyChangedProps(new Thing(), { vertices: [[0, 0]] }, {}, none)).toBe(-1);
  });
});

test('toVector2 allocates, copyVector2 does not', () => {
  const v = toVector2([3, 4]);
  expect(v).toBeInstanceOf(Vector2);
  expect(copyVector2(v, { x: 1, y: 2 })).toBe(v);
});

test('props compare by value: inline tuples, {x, y} and vertex lists with equal contents are unchanged', () => {
  expect(samePropValue([1, 2], [1, 2])).toBe(true);
  expect(samePropValue([1, 2], [1, 3])).toBe(false);
  expect(samePropValue({ x: 1, y: 2 }, new Vector2(1, 2))).toBe(true);
  expect(samePropValue([[0, 0], { x: 1, y: 1 }], [[0, 0], { x: 1, y: 1 }])).toBe(true);
  expect(samePropValue({ kind: 'bevel', width: 4 }, { kind: 'bevel', width: 4 })).toBe(true);
  expect(samePropValue({ kind: 'bevel', width: 4 }, { kind: 'bevel', width: 5 })).toBe(false);
  expect(samePropValue({ kind: 'dome', size: 4 }, { kind: 'bevel', width: 4 })).toBe(false);
  expect(
    samePropValue(
      [[0, 0]],
      [
        [0, 0],
        [1, 1],
      ],
    ),
  ).toBe(false);
  expect(samePropValue('red', 'red')).toBe(true);
  expect(samePropValue(NaN, NaN)).toBe(true);
});
