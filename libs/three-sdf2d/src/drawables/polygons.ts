import type { Vector2 } from 'three';
import { defineShape, type ShapeDescriptor } from './descriptor.js';
import { Shape, type ShapeColorOptions } from './shape.js';

const polygonGlsl = (n: number) => `float sdfPolygon(vec2 p, vec2 v[${n}]) {
  float d = dot(p - v[0], p - v[0]);
  float s = 1.0;
  for (int i = 0, j = ${n - 1}; i < ${n}; j = i, i++) {
    vec2 e = v[j] - v[i];
    vec2 w = p - v[i];
    vec2 b = w - e * clamp(dot(w, e) / max(dot(e, e), 1e-12), 0.0, 1.0);
    d = min(d, dot(b, b));
    bvec3 c = bvec3(p.y >= v[i].y, p.y < v[j].y, e.x * w.y > e.y * w.x);
    if (all(c) || all(not(c))) s = -s;
  }
  return s * sqrt(d);
}`;

/** Bounding circle of the vertices: the polygon lies inside it, so its distance is a lower bound. */
export function boundingCircleDistance(vertices: readonly Vector2[], p: Vector2): number {
  let cx = 0;
  let cy = 0;
  for (const v of vertices) {
    cx += v.x;
    cy += v.y;
  }
  cx /= vertices.length;
  cy /= vertices.length;
  let r = 0;
  for (const v of vertices) r = Math.max(r, Math.hypot(v.x - cx, v.y - cy));
  return Math.hypot(p.x - cx, p.y - cy) - r;
}

/**
 * Depth of the vertices' centroid below the outline (a lower estimate of the inner radius, exact
 * for regular polygons), or −1 when the centroid lies outside (some concave polygons).
 */
export function centroidDepth(vertices: readonly Vector2[]): number {
  let cx = 0;
  let cy = 0;
  for (const v of vertices) {
    cx += v.x / vertices.length;
    cy += v.y / vertices.length;
  }
  let nearest = Number.POSITIVE_INFINITY;
  let inside = false;
  for (let i = 0, j = vertices.length - 1; i < vertices.length; j = i, i++) {
    const a = vertices[i]!;
    const b = vertices[j]!;
    const ex = b.x - a.x;
    const ey = b.y - a.y;
    const t = Math.min(
      1,
      Math.max(0, ((cx - a.x) * ex + (cy - a.y) * ey) / Math.max(ex * ex + ey * ey, 1e-12)),
    );
    nearest = Math.min(nearest, Math.hypot(cx - a.x - ex * t, cy - a.y - ey * t));
    if (a.y > cy !== b.y > cy && cx < a.x + ((cy - a.y) / (b.y - a.y)) * ex) inside = !inside;
  }
  return inside ? nearest : -1;
}

const polygons = new Map<number, ShapeDescriptor<Polygon>>();
const noisyPolygons = new Map<number, ShapeDescriptor<NoisyPolygon>>();

/** Descriptor for polygons with exactly `n` vertices (one GPU type per vertex count). */
export function polygonDescriptor(n: number): ShapeDescriptor<Polygon> {
  let d = polygons.get(n);
  if (!d) {
    d = defineShape<Polygon>({
      name: `polygon${n}`,
      properties: { vertices: { kind: 'position', count: n } },
      glsl: `${polygonGlsl(n)}\nfloat sdf(vec2 p, vec2 v[${n}]) { return sdfPolygon(p, v); }`,
      lowerBound: (s, p) => boundingCircleDistance(s.vertices, p),
      innerRadius: (s) => centroidDepth(s.vertices),
      steps: [0, 1, 2, 4, 8, 16],
    });
    polygons.set(n, d);
  }
  return d;
}

/** Descriptor for noisy polygons with exactly `n` vertices. */
export function noisyPolygonDescriptor(n: number): ShapeDescriptor<NoisyPolygon> {
  let d = noisyPolygons.get(n);
  if (!d) {
    d = defineShape<NoisyPolygon>({
      name: `noisyPolygon${n}`,
      properties: {
        vertices: { kind: 'position', count: n },
        noiseOffset: 'vector',
        noiseAmplitude: 'float',
        noiseScale: 'float',
      },
      textures: ['noiseTexture'],
      glsl: `${polygonGlsl(n)}
float sdf(vec2 p, vec2 v[${n}], vec2 offset, float amplitude, float scale) {
  float n = texture(noiseTexture, worldPosition(p) / scale + offset).r;
  return sdfPolygon(p, v) + amplitude * (2.0 * n - 1.0);
}`,
      lowerBound: (s, p) => boundingCircleDistance(s.vertices, p) - Math.abs(s.noiseAmplitude),
      innerRadius: (s) => centroidDepth(s.vertices),
      steps: [0, 1, 2, 4, 8, 16],
    });
    noisyPolygons.set(n, d);
  }
  return d;
}

/** A simple polygon (convex or not) with any number ≥ 3 of vertices; keep the count fixed per instance. */
export class Polygon extends Shape {
  readonly descriptor: ShapeDescriptor<this>;
  constructor(
    public vertices: Vector2[],
    options?: ShapeColorOptions,
  ) {
    super(options);
    if (vertices.length < 3) throw new Error('three-sdf2d: Polygon needs at least 3 vertices');
    this.descriptor = polygonDescriptor(vertices.length) as ShapeDescriptor<this>;
  }
}

/** Options of {@link NoisyPolygon}. */
export interface NoisyPolygonOptions extends ShapeColorOptions {
  /** Outline displacement in world units. @defaultValue 10 % of the bounding radius */
  noiseAmplitude?: number;
  /** World units per noise-texture repeat. @defaultValue 1000 */
  noiseScale?: number;
}

/**
 * A polygon whose outline is displaced by `settings.textures.noiseTexture` (a built-in value noise is
 * used when absent). Animate `noiseOffset` (texture UV units) to make the outline move.
 */
export class NoisyPolygon extends Shape {
  readonly descriptor: ShapeDescriptor<this>;
  noiseOffset: Vector2;
  noiseAmplitude: number;
  noiseScale: number;
  constructor(
    public vertices: Vector2[],
    options: NoisyPolygonOptions & { noiseOffset?: Vector2 } = {},
  ) {
    super(options);
    if (vertices.length < 3) throw new Error('three-sdf2d: NoisyPolygon needs at least 3 vertices');
    this.descriptor = noisyPolygonDescriptor(vertices.length) as ShapeDescriptor<this>;
    const first = vertices[0]!;
    this.noiseOffset = options.noiseOffset ?? first.clone().set(0, 0);
    const radius = -boundingCircleDistance(vertices, first.clone().set(0, 0).copy(centroid(vertices)));
    this.noiseAmplitude = options.noiseAmplitude ?? 0.1 * radius;
    this.noiseScale = options.noiseScale ?? 1000;
  }
}

function centroid(vertices: readonly Vector2[]): Vector2 {
  const c = vertices[0]!.clone().set(0, 0);
  for (const v of vertices) c.add(v);
  return c.divideScalar(vertices.length);
}
