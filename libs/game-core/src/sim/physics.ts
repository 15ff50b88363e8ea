import {
  ALIGN_RATE,
  CHARACTER_DRAG,
  FOOT_RADIUS,
  GRAVITY_EXPONENT,
  GRAVITY_MAX,
  GRAVITY_RANGE,
  GRAVITY_REFERENCE_DISTANCE,
  GRAVITY_SCALE,
  HEAD_OFFSET_Y,
  MOVEMENT_FORCE,
  ON_PLANET_DISTANCE,
} from '../rules/constants.js';
import { planetSdf } from '../sdf/planet.js';
import type { Character, CircleBody } from './character.js';
import { refreshNearby, type TraceResult, traceCircle } from './collide.js';
import type { Planet, World } from './world.js';

/** Mean rest offset of the three circles in the frame (only y is non-zero). */
const MEAN_OFFSET_Y = HEAD_OFFSET_Y / 3;
const trace: TraceResult = { x: 0, y: 0, t: 0, hit: false, nx: 0, ny: 0 };
const gravity = { x: 0, y: 0 };
/** Spring force per circle (x, y interleaved), reused every step. */
const springForce = new Float64Array(6);

/**
 * Gravity at (x, y) from `planets` into `out`: each planet pulls toward its centre with
 * 5000 · ((800 / d)^1.5 − 1) clamped to [0, 50000], d = distance to the centre minus the mean radius.
 */
export function gravityAt(
  planets: readonly Planet[],
  x: number,
  y: number,
  out: { x: number; y: number },
): void {
  out.x = 0;
  out.y = 0;
  for (let i = 0; i < planets.length; i++) {
    const p = planets[i] as Planet;
    const dx = p.x - x;
    const dy = p.y - y;
    const dist = Math.sqrt(dx * dx + dy * dy);
    const d = dist - p.radius;
    if (d >= GRAVITY_RANGE || dist < 1e-9) continue;
    const ratio = GRAVITY_REFERENCE_DISTANCE / Math.max(d, 1);
    const mag = Math.min(GRAVITY_MAX, Math.max(0, GRAVITY_SCALE * (ratio ** GRAVITY_EXPONENT - 1)));
    out.x += (dx / dist) * mag;
    out.y += (dy / dist) * mag;
  }
}

function wrapAngle(a: number): number {
  return a - Math.PI * 2 * Math.floor((a + Math.PI) / (Math.PI * 2));
}

/** Recomputes the frame origin and mean velocity from the circles (rigid fit of the rest shape). */
export function syncFrame(ch: Character): void {
  const [a, b, c] = ch.circles;
  const s = Math.sin(ch.angle);
  const co = Math.cos(ch.angle);
  ch.x = (a.x + b.x + c.x) / 3 + s * MEAN_OFFSET_Y;
  ch.y = (a.y + b.y + c.y) / 3 - co * MEAN_OFFSET_Y;
  ch.vx = (a.vx + b.vx + c.vx) / 3;
  ch.vy = (a.vy + b.vy + c.vy) / 3;
}

function moveCircle(planets: readonly Planet[], body: CircleBody, dt: number): void {
  let dx = body.vx * dt;
  let dy = body.vy * dt;
  // Two passes: stop at the contact, then slide the remainder along the surface.
  for (let pass = 0; pass < 2; pass++) {
    traceCircle(planets, body.x, body.y, body.r, dx, dy, trace);
    body.x = trace.x;
    body.y = trace.y;
    if (!trace.hit) return;
    const vn = body.vx * trace.nx + body.vy * trace.ny;
    if (vn < 0) {
      body.vx -= vn * trace.nx;
      body.vy -= vn * trace.ny;
    }
    const rest = 1 - trace.t;
    dx *= rest;
    dy *= rest;
    const dn = dx * trace.nx + dy * trace.ny;
    if (dn < 0) {
      dx -= dn * trace.nx;
      dy -= dn * trace.ny;
    }
    if (dx * dx + dy * dy < 1e-12) return;
  }
}

/**
 * One fixed step of a living character: gravity from nearby planets, alignment of the frame to it,
 * movement force, springs pulling the three circles to their rest places (internal forces only:
 * their mean is removed, so springs never propel the character), implicit drag, then every circle
 * is sphere-traced along its displacement and slides on contact.
 */
export function stepCharacter(world: World, ch: Character, dt: number): void {
  refreshNearby(world, ch);
  const planets = ch.nearby;
  gravityAt(planets, ch.x, ch.y, gravity);
  const gl = Math.hypot(gravity.x, gravity.y);
  if (gl > 1e-6) {
    const target = Math.atan2(gravity.x, -gravity.y);
    ch.angle = wrapAngle(ch.angle + wrapAngle(target - ch.angle) * (1 - Math.exp(-ALIGN_RATE * dt)));
  }
  const co = Math.cos(ch.angle);
  const s = Math.sin(ch.angle);
  const circles = ch.circles;
  // Spring targets are measured from the frame fitted to the current circle positions.
  const ox = (circles[0].x + circles[1].x + circles[2].x) / 3 + s * MEAN_OFFSET_Y;
  const oy = (circles[0].y + circles[1].y + circles[2].y) / 3 - co * MEAN_OFFSET_Y;
  let mfx = 0;
  let mfy = 0;
  for (let i = 0; i < 3; i++) {
    const b = circles[i] as CircleBody;
    const fx = b.k * (ox + co * b.ox - s * b.oy - b.x);
    const fy = b.k * (oy + s * b.ox + co * b.oy - b.y);
    springForce[i * 2] = fx;
    springForce[i * 2 + 1] = fy;
    mfx += fx / 3;
    mfy += fy / 3;
  }
  const ax = gravity.x + ch.moveX * MOVEMENT_FORCE;
  const ay = gravity.y + ch.moveY * MOVEMENT_FORCE;
  const damp = 1 / (1 + CHARACTER_DRAG * dt);
  for (let i = 0; i < 3; i++) {
    const b = circles[i] as CircleBody;
    const fx = (springForce[i * 2] as number) - mfx;
    const fy = (springForce[i * 2 + 1] as number) - mfy;
    b.vx = (b.vx + (ax + fx) * dt) * damp;
    b.vy = (b.vy + (ay + fy) * dt) * damp;
    moveCircle(planets, b, dt);
  }
  syncFrame(ch);
  ch.planetId = -1;
  for (let i = 0; i < planets.length; i++) {
    const p = planets[i] as Planet;
    if (planetSdf(p, ch.x, ch.y) < FOOT_RADIUS + ON_PLANET_DISTANCE) {
      ch.planetId = p.id;
      break;
    }
  }
}
