import { Vector2 } from 'three';
import { defineShape } from './descriptor.js';
import { Shape, type ShapeColorOptions } from './shape.js';

const boxGlsl = `float sdfBox(vec2 p, vec2 center, vec2 halfSize, float rotation) {
  vec2 q = p - center;
  float c = cos(rotation); float s = sin(rotation);
  q = vec2(c * q.x + s * q.y, -s * q.x + c * q.y);
  vec2 d = abs(q) - halfSize;
  return length(max(d, 0.0)) + min(max(d.x, d.y), 0.0);
}`;

/** Descriptor of {@link RotatedRectangle}. */
export const rotatedRectangleDescriptor = defineShape<RotatedRectangle>({
  name: 'rotatedRectangle',
  properties: { center: 'position', size: 'vector', rotation: 'float' },
  glsl: `${boxGlsl}
float sdf(vec2 p, vec2 center, vec2 size, float rotation) { return sdfBox(p, center, 0.5 * size, rotation); }`,
  lowerBound: (s, p) => p.distanceTo(s.center) - 0.5 * Math.hypot(s.size.x, s.size.y),
  // The inscribed disc lies inside the box (rounded corners do not reach it).
  upperBound: (s, p) => p.distanceTo(s.center) - 0.5 * Math.min(Math.abs(s.size.x), Math.abs(s.size.y)),
  innerRadius: (s) => 0.5 * Math.min(Math.abs(s.size.x), Math.abs(s.size.y)),
});

/** A rectangle of full `size`, rotated counter-clockwise by `rotation` radians around `center`. */
export class RotatedRectangle extends Shape {
  readonly descriptor = rotatedRectangleDescriptor;
  constructor(
    public center = new Vector2(),
    public size = new Vector2(1, 1),
    public rotation = 0,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}

/** Descriptor of {@link RoundedBox}. */
export const roundedBoxDescriptor = defineShape<RoundedBox>({
  name: 'roundedBox',
  properties: { center: 'position', size: 'vector', rotation: 'float', cornerRadius: 'float' },
  glsl: `${boxGlsl}
float sdf(vec2 p, vec2 center, vec2 size, float rotation, float r) {
  float rr = min(r, 0.5 * min(size.x, size.y));
  return sdfBox(p, center, 0.5 * size - rr, rotation) - rr;
}`,
  lowerBound: (s, p) => p.distanceTo(s.center) - 0.5 * Math.hypot(s.size.x, s.size.y),
  // The inscribed disc lies inside the box (rounded corners do not reach it).
  upperBound: (s, p) => p.distanceTo(s.center) - 0.5 * Math.min(Math.abs(s.size.x), Math.abs(s.size.y)),
  innerRadius: (s) => 0.5 * Math.min(Math.abs(s.size.x), Math.abs(s.size.y)),
});

/** A rotated rectangle with rounded corners of `cornerRadius`. */
export class RoundedBox extends Shape {
  readonly descriptor = roundedBoxDescriptor;
  constructor(
    public center = new Vector2(),
    public size = new Vector2(1, 1),
    public cornerRadius = 0.1,
    public rotation = 0,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}
