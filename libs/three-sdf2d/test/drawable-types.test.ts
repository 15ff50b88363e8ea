import { Vector2 } from 'three';
import { describe, expect, expectTypeOf, test } from 'vitest';
import {
  Capsule,
  Circle,
  CircleLight,
  type Drawable,
  defineShape,
  InvertedTunnel,
  Polygon,
  RoundedBox,
  Shape,
  type ShapeDescriptor,
} from '../src/index.js';

class Ring extends Shape {
  readonly descriptor: ShapeDescriptor<this> = ringDescriptor;
  constructor(
    public center: Vector2,
    public radius: number,
  ) {
    super();
  }
}
const ringDescriptor = defineShape<Ring>({
  name: 'testRing',
  properties: { center: 'position', radius: 'float' },
  glsl: 'float sdf(vec2 p, vec2 c, float r) { return abs(length(p - c) - r); }',
  lowerBound: (s, p) => Math.abs(p.distanceTo(s.center) - s.radius),
});

describe('drawable types', () => {
  // Bindings (react-sdf2d) pass subclasses where a Shape or Drawable is expected: the descriptor's
  // bounds are methods, so ShapeDescriptor<Circle> is a ShapeDescriptor<Shape>.
  test('built-in and user shapes are Shapes and Drawables without an adapter', () => {
    expectTypeOf<Circle>().toExtend<Shape>();
    expectTypeOf<Capsule>().toExtend<Drawable>();
    expectTypeOf<Ring>().toExtend<Drawable>();
    const all: Drawable[] = [
      new Circle(new Vector2(0, 0), 1),
      new Capsule(new Vector2(0, 0), new Vector2(1, 0), 0.5),
      new RoundedBox(new Vector2(0, 0), new Vector2(1, 1), 0.1, 0),
      new Polygon([new Vector2(0, 0), new Vector2(1, 0), new Vector2(0, 1)]),
      new InvertedTunnel(new Vector2(0, 0), new Vector2(1, 0), 1, 1),
      new Ring(new Vector2(0, 0), 2),
      new CircleLight(new Vector2(0, 0), 0xffffff, 1),
    ];
    const shapes = all.filter((d): d is Shape => d instanceof Shape);
    expect(shapes).toHaveLength(6);
    expect(shapes[5]!.lowerBound(new Vector2(5, 0))).toBe(3);
  });
});
