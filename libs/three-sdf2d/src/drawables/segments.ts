import { Vector2 } from 'three';
import { defineShape } from './descriptor.js';
import { Shape, type ShapeColorOptions, segmentDistance } from './shape.js';

const capsuleDistance = (s: Capsule, p: Vector2) => segmentDistance(p, s.from, s.to) - s.radius;

/** Descriptor of {@link Capsule}. */
export const capsuleDescriptor = defineShape<Capsule>({
  name: 'capsule',
  properties: { from: 'position', to: 'position', radius: 'float' },
  glsl: `float sdf(vec2 p, vec2 a, vec2 b, float r) {
  vec2 e = b - a; vec2 w = p - a;
  float t = clamp(dot(w, e) / max(dot(e, e), 1e-12), 0.0, 1.0);
  return length(w - e * t) - r;
}`,
  // Exact, so both bounds.
  lowerBound: capsuleDistance,
  upperBound: capsuleDistance,
  innerRadius: (s) => s.radius,
});

/** A segment with round caps (a stadium). */
export class Capsule extends Shape {
  readonly descriptor = capsuleDescriptor;
  constructor(
    public from = new Vector2(),
    public to = new Vector2(1, 0),
    public radius = 1,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}

// Tapered capsule: the convex hull of two circles (after Inigo Quilez' uneven capsule).
const taperedGlsl = `float sdfTapered(vec2 p, vec2 a, vec2 b, float ra, float rb) {
  p -= a; b -= a;
  float h = max(dot(b, b), 1e-12);
  vec2 q = vec2(dot(p, vec2(b.y, -b.x)), dot(p, b)) / h;
  q.x = abs(q.x);
  float k0 = (ra - rb) / sqrt(h);
  if (abs(k0) >= 1.0) return length(p - (ra > rb ? vec2(0.0) : b)) - max(ra, rb);
  float bb = ra - rb;
  vec2 c = vec2(sqrt(h - bb * bb), bb);
  float k = c.x * q.y - c.y * q.x;
  float m = dot(c, q);
  float n = dot(q, q);
  if (k < 0.0) return sqrt(h * n) - ra;
  if (k > c.x) return sqrt(h * (n + 1.0 - 2.0 * q.y)) - rb;
  return m - ra;
}`;

const taperedBound = (s: Droplet | InvertedTunnel, p: Vector2) =>
  segmentDistance(p, s.from, s.to) - Math.max(s.fromRadius, s.toRadius);

/** Descriptor of {@link Droplet}. */
export const dropletDescriptor = defineShape<Droplet>({
  name: 'droplet',
  properties: { from: 'position', to: 'position', fromRadius: 'float', toRadius: 'float' },
  glsl: `${taperedGlsl}
float sdf(vec2 p, vec2 a, vec2 b, float ra, float rb) { return sdfTapered(p, a, b, ra, rb); }`,
  lowerBound: taperedBound,
  // Both end discs lie inside the droplet.
  upperBound: (s, p) => Math.min(p.distanceTo(s.from) - s.fromRadius, p.distanceTo(s.to) - s.toRadius),
  innerRadius: (s) => Math.max(s.fromRadius, s.toRadius),
});

/** A tapered capsule from a circle of `fromRadius` at `from` to one of `toRadius` at `to`. */
export class Droplet extends Shape {
  readonly descriptor = dropletDescriptor;
  constructor(
    public from = new Vector2(),
    public to = new Vector2(1, 0),
    public fromRadius = 1,
    public toRadius = 0.5,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}

/** Descriptor of {@link InvertedTunnel}: a noisy tapered capsule carved out of solid. */
export const invertedTunnelDescriptor = defineShape<InvertedTunnel>({
  name: 'invertedTunnel',
  properties: {
    from: 'position',
    to: 'position',
    fromRadius: 'float',
    toRadius: 'float',
    noiseAmplitude: 'float',
  },
  textures: ['noiseTexture'],
  glsl: `${taperedGlsl}
float sdf(vec2 p, vec2 a, vec2 b, float ra, float rb, float amplitude) {
  float n = texture(noiseTexture, worldPosition(p) / 512.0).r;
  return sdfTapered(p, a, b, ra, rb) + amplitude * (2.0 * n - 1.0);
}`,
  combine: 'inverted',
  lowerBound: (s, p) => taperedBound(s, p) - Math.abs(s.noiseAmplitude),
});

/**
 * A tunnel (tapered capsule with noisy walls) of empty space carved out of solid: everything outside
 * the union of all tunnels is wall. Walls take the colour of the nearest tunnel.
 * Needs `settings.textures.noiseTexture` (a built-in value-noise texture is used when absent).
 */
export class InvertedTunnel extends Shape {
  readonly descriptor = invertedTunnelDescriptor;
  /** Wall displacement by noise, in world units. */
  noiseAmplitude: number;
  constructor(
    public from = new Vector2(),
    public to = new Vector2(1, 0),
    public fromRadius = 1,
    public toRadius = 1,
    options?: ShapeColorOptions & { noiseAmplitude?: number },
  ) {
    super(options);
    this.noiseAmplitude = options?.noiseAmplitude ?? 0.15 * Math.min(fromRadius, toRadius);
  }
}
