import { type FieldWith, sdfNormalWith } from '../sdf/shapes.js';
import type { World } from './world.js';
import { type Planet, planetsSdf } from './world.js';

/** Sphere-tracing stops this close to a surface (world units). */
const SKIN = 0.25;
/** Step shrink: the outline noise makes the planet SDF up to ~1.2-Lipschitz, so steps of d/1.2 never overshoot. */
const STEP_SCALE = 0.83;
const MAX_STEPS = 24;
/** Central-difference step for normals. */
const NORMAL_EPS = 0.5;
/** Neighbourhood cache: query ±BOX, reuse while the object stays within ±VALID of the query centre. */
const NEAR_BOX = 400;
const NEAR_VALID = 250;

/** Result of a trace, written into a reused object. */
export interface TraceResult {
  x: number;
  y: number;
  /** Fraction of the displacement travelled. */
  t: number;
  hit: boolean;
  /** Surface normal at the stop point (valid when `hit`). */
  nx: number;
  ny: number;
}

/** Something that caches the planets around it. */
export interface NearbyCache {
  readonly x: number;
  readonly y: number;
  queryX: number;
  queryY: number;
  readonly nearby: Planet[];
}

/**
 * Refreshes `obj.nearby` from the world's index when `obj` left its cached box. The index holds
 * planet boxes grown by the gravity range, so the list covers gravity and collisions alike.
 */
export function refreshNearby(world: World, obj: NearbyCache): void {
  if (Math.abs(obj.x - obj.queryX) < NEAR_VALID && Math.abs(obj.y - obj.queryY) < NEAR_VALID) return;
  obj.queryX = obj.x;
  obj.queryY = obj.y;
  world.planetIndex.query(obj.x - NEAR_BOX, obj.y - NEAR_BOX, obj.x + NEAR_BOX, obj.y + NEAR_BOX, obj.nearby);
}

const planetsField: FieldWith<readonly Planet[]> = (planets, x, y) =>
  planetsSdf(planets, planets.length, x, y);
const normal = { x: 0, y: 1 };

/** Unit normal of the planets' field at (x, y) (game-core's one `sdfNormalWith`), into `out.nx/ny`. */
export function fieldNormal(planets: readonly Planet[], x: number, y: number, out: TraceResult): void {
  sdfNormalWith(planetsField, planets, x, y, NORMAL_EPS, normal);
  out.nx = normal.x;
  out.ny = normal.y;
}

/**
 * Sphere-traces a circle of radius r from (x, y) along (dx, dy) against `planets`, stopping at the
 * first contact. A circle already touching a surface moves the whole way and is then pushed out
 * along the normal, which turns motion into the surface into sliding along it.
 */
export function traceCircle(
  planets: readonly Planet[],
  x: number,
  y: number,
  r: number,
  dx: number,
  dy: number,
  out: TraceResult,
): TraceResult {
  const n = planets.length;
  const len = Math.sqrt(dx * dx + dy * dy);
  out.hit = false;
  out.t = 1;
  let d = planetsSdf(planets, n, x, y) - r;
  if (d >= SKIN && len > 1e-9) {
    const ux = dx / len;
    const uy = dy / len;
    let t = 0;
    for (let i = 0; i < MAX_STEPS && t < len; i++) {
      t = Math.min(len, t + d * STEP_SCALE);
      d = planetsSdf(planets, n, x + ux * t, y + uy * t) - r;
      if (d < SKIN) {
        out.hit = true;
        break;
      }
    }
    out.x = x + ux * t;
    out.y = y + uy * t;
    out.t = t / len;
  } else {
    out.x = x + dx;
    out.y = y + dy;
    d = len > 1e-9 ? planetsSdf(planets, n, out.x, out.y) - r : d;
    out.hit = d < SKIN;
  }
  if (out.hit) {
    fieldNormal(planets, out.x, out.y, out);
    if (d < 0) {
      out.x -= out.nx * d;
      out.y -= out.ny * d;
    }
  }
  return out;
}
