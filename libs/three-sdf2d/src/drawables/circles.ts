import { Vector2 } from 'three';
import { defineShape } from './descriptor.js';
import { Shape, type ShapeColorOptions } from './shape.js';

const circleGlsl = 'float sdf(vec2 p, vec2 center, float radius) { return length(p - center) - radius; }';
/** The exact distance to a disc: a lower and an upper bound at once. */
const discDistance = (s: { center: Vector2; radius: number }, p: Vector2) =>
  p.distanceTo(s.center) - s.radius;

/** Descriptor of {@link Circle} (and {@link ColorfulCircle}). */
export const circleDescriptor = defineShape<Circle>({
  name: 'circle',
  properties: { center: 'position', radius: 'float' },
  glsl: circleGlsl,
  lowerBound: discDistance,
  upperBound: discDistance,
  innerRadius: (s) => s.radius,
  steps: [0, 1, 2, 4, 8, 16, 32, 64],
});

/** A filled circle. */
export class Circle extends Shape {
  readonly descriptor = circleDescriptor;
  constructor(
    public center = new Vector2(),
    public radius = 1,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}

/**
 * A circle whose colour is a palette entry per instance (working in three-sdf2d, broken in sdf-2d).
 * Same GPU type as {@link Circle}; change `paletteIndex` freely.
 */
export class ColorfulCircle extends Circle {
  constructor(
    center = new Vector2(),
    radius = 1,
    paletteIndex = 0,
    options?: Omit<ShapeColorOptions, 'paletteIndex'>,
  ) {
    super(center, radius, { ...options, paletteIndex });
  }
}

/** Blend reach of {@link MetaCircle}'s smooth union, in world units. */
export const META_CIRCLE_SMOOTHING = 16;

/** Descriptor of {@link MetaCircle}: circles merged by an exponential smooth union. */
export const metaCircleDescriptor = defineShape<MetaCircle>({
  name: 'metaCircle',
  properties: { center: 'position', radius: 'float' },
  glsl: circleGlsl,
  combine: { mode: 'smooth', smoothing: META_CIRCLE_SMOOTHING },
  // The smooth union reaches at most smoothing·log2(n) beyond the nearest member; n ≤ 256 here.
  lowerBound: (s, p) => p.distanceTo(s.center) - s.radius - META_CIRCLE_SMOOTHING * 8,
  // The smooth union is never above any member's own distance.
  upperBound: discDistance,
  innerRadius: (s) => s.radius,
});

/** A circle that melts into nearby MetaCircles (smooth union). */
export class MetaCircle extends Shape {
  readonly descriptor = metaCircleDescriptor;
  constructor(
    public center = new Vector2(),
    public radius = 1,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}

/** Descriptor of {@link Hexagon}. */
export const hexagonDescriptor = defineShape<Hexagon>({
  name: 'hexagon',
  properties: { center: 'position', radius: 'float' },
  // Flat-topped regular hexagon; radius = circumradius (centre to corner).
  glsl: `float sdf(vec2 p, vec2 center, float radius) {
  const vec3 k = vec3(-0.866025404, 0.5, 0.577350269);
  vec2 q = abs(p - center);
  float r = radius * 0.866025404;
  q -= 2.0 * min(dot(k.xy, q), 0.0) * k.xy;
  q -= vec2(clamp(q.x, -k.z * r, k.z * r), r);
  return length(q) * sign(q.y);
}`,
  lowerBound: (s, p) => p.distanceTo(s.center) - s.radius,
  // The inscribed disc (radius = apothem) lies inside the hexagon.
  upperBound: (s, p) => p.distanceTo(s.center) - s.radius * 0.866025404,
  innerRadius: (s) => s.radius * 0.866025404,
});

/** A regular hexagon with flat top and bottom; `radius` is centre to corner. */
export class Hexagon extends Shape {
  readonly descriptor = hexagonDescriptor;
  constructor(
    public center = new Vector2(),
    public radius = 1,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}
