import {
  PLANET_ANGLE_JITTER,
  PLANET_NOISE_AMPLITUDE,
  PLANET_VERTEX_COUNT,
  PLANET_VERTEX_JITTER,
} from '../rules/constants.js';
import { type Aabb, polygonSdf, type Vec2 } from './shapes.js';

/**
 * Outline noise of a planet: `amplitude · Σ sin(frequencies[i] · θ + phases[i]) / 3`, θ the angle
 * around the centre. Integer frequencies keep it seamless; a shader can evaluate it identically.
 */
export interface PlanetNoise {
  readonly amplitude: number;
  readonly frequencies: readonly [number, number, number];
  readonly phases: readonly [number, number, number];
}

/**
 * The static shape of a planet, exactly what the server collides with:
 * `sdf(p) = polygonSdf(p, vertices) − noise(atan2(p − centre))`.
 * Draw it as three-sdf2d's `Polygon(vertices)` (noise is a few % of the radius) or, to match
 * exactly, as the dense `planetOutline(shape, n)`.
 */
export interface PlanetShape {
  /** Centre, world units. */
  readonly x: number;
  readonly y: number;
  /** Mean distance from centre to the vertices; gravity uses the surface as centre minus this. */
  readonly radius: number;
  /** The noisy 7-gon's vertices in world space, counter-clockwise. */
  readonly vertices: readonly Vec2[];
  /** The same vertices interleaved [x0, y0, x1, y1, …] for the SDF. */
  readonly xy: Float64Array;
  readonly noise: PlanetNoise;
  /** No point of the shape is further than this from the centre. */
  readonly boundRadius: number;
  readonly bbox: Aabb;
}

/** Evaluates the planet's outline noise at angle θ (radians). */
export function planetNoise(noise: PlanetNoise, theta: number): number {
  const f = noise.frequencies;
  const p = noise.phases;
  return (
    (noise.amplitude *
      (Math.sin(f[0] * theta + p[0]) + Math.sin(f[1] * theta + p[1]) + Math.sin(f[2] * theta + p[2]))) /
    3
  );
}

/**
 * Signed distance to a planet. Beyond the bounding circle it returns the distance to that circle,
 * a cheap lower bound, which is all sphere tracing and range tests need there.
 */
export function planetSdf(planet: PlanetShape, px: number, py: number): number {
  const dx = px - planet.x;
  const dy = py - planet.y;
  const dist = Math.sqrt(dx * dx + dy * dy);
  if (dist > planet.boundRadius) return dist - planet.boundRadius;
  return polygonSdf(px, py, planet.xy) - planetNoise(planet.noise, Math.atan2(dy, dx));
}

/**
 * Builds a noisy 7-gon of the given mean radius from a random source in [0, 1).
 * Angles stay sorted (jitter < half a sector), so the outline is star-shaped around the centre.
 */
export function createPlanetShape(x: number, y: number, radius: number, rand: () => number): PlanetShape {
  const n = PLANET_VERTEX_COUNT;
  const sector = (Math.PI * 2) / n;
  const start = rand() * sector;
  const vertices: Vec2[] = [];
  const xy = new Float64Array(n * 2);
  let sum = 0;
  let far = 0;
  const radii: number[] = [];
  for (let i = 0; i < n; i++) {
    const r = radius * (1 + (rand() * 2 - 1) * PLANET_VERTEX_JITTER);
    radii.push(r);
    sum += r;
  }
  // Rescale so the vertices' mean radius equals `radius` exactly.
  const scale = (radius * n) / sum;
  for (let i = 0; i < n; i++) {
    const a = start + sector * (i + (rand() * 2 - 1) * PLANET_ANGLE_JITTER);
    const r = (radii[i] as number) * scale;
    const vx = x + Math.cos(a) * r;
    const vy = y + Math.sin(a) * r;
    vertices.push({ x: vx, y: vy });
    xy[i * 2] = vx;
    xy[i * 2 + 1] = vy;
    if (r > far) far = r;
  }
  const amplitude = radius * PLANET_NOISE_AMPLITUDE;
  const noise: PlanetNoise = {
    amplitude,
    frequencies: [3 + Math.floor(rand() * 3), 7 + Math.floor(rand() * 4), 13 + Math.floor(rand() * 6)],
    phases: [rand() * Math.PI * 2, rand() * Math.PI * 2, rand() * Math.PI * 2],
  };
  const boundRadius = far + amplitude;
  return {
    x,
    y,
    radius,
    vertices,
    xy,
    noise,
    boundRadius,
    bbox: { minX: x - boundRadius, minY: y - boundRadius, maxX: x + boundRadius, maxY: y + boundRadius },
  };
}

/**
 * A dense outline of the exact collision shape (`segments` points, counter-clockwise), found by
 * bisecting the SDF along rays from the centre. Drawing it as a polygon matches the physics.
 */
export function planetOutline(planet: PlanetShape, segments: number): Vec2[] {
  const out: Vec2[] = [];
  for (let i = 0; i < segments; i++) {
    const a = (i / segments) * Math.PI * 2;
    const ux = Math.cos(a);
    const uy = Math.sin(a);
    let lo = 0;
    let hi = planet.boundRadius;
    for (let k = 0; k < 40; k++) {
      const mid = (lo + hi) / 2;
      if (planetSdf(planet, planet.x + ux * mid, planet.y + uy * mid) < 0) lo = mid;
      else hi = mid;
    }
    out.push({ x: planet.x + ux * lo, y: planet.y + uy * lo });
  }
  return out;
}
