import {
  ENERGY_REGEN,
  MAX_ENERGY,
  MAX_SHOT_STRENGTH,
  MIN_SHOT_STRENGTH,
  POINTS_PER_KILL,
  PROJECTILE_FADE,
  PROJECTILE_MAX_BOUNCES,
  PROJECTILE_RADIUS,
  PROJECTILE_RESTITUTION,
  PROJECTILE_SPEED,
  SHOT_ENERGY_FRACTION,
  SHOT_INTERVAL,
  type Team,
} from '../rules/constants.js';
import type { Character, CircleBody } from './character.js';
import { refreshNearby, type TraceResult, traceCircle } from './collide.js';
import type { SimEvent } from './events.js';
import type { PoseHistory } from './history.js';
import { Projectile } from './projectile.js';
import type { World } from './world.js';

/** What shooting and projectiles read and change (a `Simulation` is one); tests pass their own. */
export interface CombatState {
  readonly world: World;
  readonly characters: readonly Character[];
  readonly byId: ReadonlyMap<string, Character>;
  readonly projectiles: Projectile[];
  /** Scores by team index. */
  readonly scores: [number, number];
  readonly tick: number;
  readonly options: { readonly respawnSeconds: number };
  /** Past circle positions, for shots of lagging players (lag compensation). */
  readonly history: PoseHistory;
  nextProjectileId: number;
  emit(event: SimEvent): void;
}

const trace: TraceResult = { x: 0, y: 0, t: 0, hit: false, nx: 0, ny: 0 };
/** A character's circles stay within this of its frame origin (head top at 115, plus spring stretch). */
const CHARACTER_REACH = 200;

/**
 * The projectile a shot puts into the world: just outside the shooter's head along the (unit) aim,
 * flying at {@link PROJECTILE_SPEED}. The one source of a shot's start, for the simulation and for
 * anything that replays a shooter's screen (tests, harnesses, client prediction).
 */
export function muzzleProjectile(
  id: number,
  shooterId: string,
  team: Team,
  head: Readonly<Pick<CircleBody, 'x' | 'y' | 'r'>>,
  aimX: number,
  aimY: number,
  strength: number,
): Projectile {
  const gap = head.r + PROJECTILE_RADIUS + 1;
  return new Projectile(
    id,
    shooterId,
    team,
    head.x + aimX * gap,
    head.y + aimY * gap,
    aimX * PROJECTILE_SPEED,
    aimY * PROJECTILE_SPEED,
    PROJECTILE_RADIUS,
    strength,
  );
}

/**
 * Regenerates energy and fires when asked: a shot takes half the current energy (max 40) as its
 * strength and leaves the head along the aim at 2500 u/s.
 */
export function stepShooting(sim: CombatState, ch: Character, dt: number): void {
  ch.energy = Math.min(MAX_ENERGY, ch.energy + ENERGY_REGEN * dt);
  if (ch.shotCooldown > 0) ch.shotCooldown -= dt;
  if (!(ch.shoot || ch.shootOnce) || ch.shotCooldown > 0) return;
  ch.shootOnce = false;
  const shotId = ch.pendingShotId;
  ch.pendingShotId = 0;
  const strength = Math.min(MAX_SHOT_STRENGTH, ch.energy * SHOT_ENERGY_FRACTION);
  // Refused (no energy): a requested shot gets no `shot` event; its client drops the prediction.
  if (strength < MIN_SHOT_STRENGTH) return;
  ch.energy -= strength;
  ch.shotCooldown = SHOT_INTERVAL;
  const p = muzzleProjectile(sim.nextProjectileId++, ch.id, ch.team, ch.head, ch.aimX, ch.aimY, strength);
  p.rewind = ch.rewindTicks;
  p.shotId = shotId;
  sim.projectiles.push(p);
  sim.emit({
    type: 'shot',
    tick: sim.tick,
    shooterId: ch.id,
    projectileId: p.id,
    x: p.x,
    y: p.y,
    strength,
    ...(shotId > 0 ? { shotId } : {}),
  });
}

const past = new Float64Array(6);

/** True when the projectile overlaps circle (x, y, r). */
function overlaps(p: Projectile, x: number, y: number, r: number): boolean {
  const dx = x - p.x;
  const dy = y - p.y;
  const rr = r + p.r;
  return dx * dx + dy * dy < rr * rr;
}

/**
 * First living enemy of the projectile's team whose circles overlap it, or null. A rewound
 * projectile meets its targets where they were `rewind` ticks ago (as its shooter saw them; the
 * positions this step produces count as tick + 1); one not alive then is not hit.
 */
function findTarget(sim: CombatState, p: Projectile): Character | null {
  const then = sim.tick + 1 - p.rewind;
  for (const ch of sim.characters) {
    if (!ch.alive || ch.team === p.team) continue;
    const [head, left, right] = ch.circles;
    if (p.rewind > 0) {
      if (!sim.history.at(ch.id, then, past)) continue;
      if (Math.abs((past[0] as number) - p.x) > CHARACTER_REACH) continue;
      if (Math.abs((past[1] as number) - p.y) > CHARACTER_REACH) continue;
      if (
        overlaps(p, past[0] as number, past[1] as number, head.r) ||
        overlaps(p, past[2] as number, past[3] as number, left.r) ||
        overlaps(p, past[4] as number, past[5] as number, right.r)
      )
        return ch;
      continue;
    }
    if (Math.abs(ch.x - p.x) > CHARACTER_REACH || Math.abs(ch.y - p.y) > CHARACTER_REACH) continue;
    for (const c of ch.circles) if (overlaps(p, c.x, c.y, c.r)) return ch;
  }
  return null;
}

/**
 * Applies damage; on death scores the kill for `attackerTeam` (the shooter may have left since)
 * and starts the respawn timer.
 */
export function damage(
  sim: CombatState,
  target: Character,
  amount: number,
  attackerId: string,
  attackerTeam: Team,
): void {
  target.health -= amount;
  if (target.health > 0) return;
  target.health = 0;
  target.alive = false;
  target.deaths++;
  target.respawnIn = sim.options.respawnSeconds;
  target.planetId = -1;
  target.killerId = attackerId !== target.id && sim.byId.has(attackerId) ? attackerId : null;
  const killer = sim.byId.get(attackerId);
  if (killer !== undefined) killer.kills++;
  sim.scores[attackerTeam] += POINTS_PER_KILL;
  sim.emit({ type: 'kill', tick: sim.tick, killerId: attackerId, victimId: target.id, team: attackerTeam });
}

/**
 * Moves every projectile: its strength fades 20/s, it bounces off planets (restitution 0.9, the
 * third contact removes it), passes through teammates and hits the first enemy it overlaps.
 */
export function stepProjectiles(sim: CombatState, dt: number): void {
  const list = sim.projectiles;
  for (const p of list) {
    p.strength -= PROJECTILE_FADE * dt;
    if (p.strength <= 0) {
      p.alive = false;
      continue;
    }
    refreshNearby(sim.world, p);
    traceCircle(p.nearby, p.x, p.y, p.r, p.vx * dt, p.vy * dt, trace);
    p.x = trace.x;
    p.y = trace.y;
    if (trace.hit) {
      const vn = p.vx * trace.nx + p.vy * trace.ny;
      if (vn < 0) {
        p.bounces++;
        if (p.bounces > PROJECTILE_MAX_BOUNCES) {
          p.alive = false;
          continue;
        }
        p.vx = (p.vx - 2 * vn * trace.nx) * PROJECTILE_RESTITUTION;
        p.vy = (p.vy - 2 * vn * trace.ny) * PROJECTILE_RESTITUTION;
      }
    }
    const target = findTarget(sim, p);
    if (target !== null) {
      p.alive = false;
      const amount = p.strength;
      sim.emit({
        type: 'hit',
        tick: sim.tick,
        projectileId: p.id,
        shooterId: p.ownerId,
        targetId: target.id,
        damage: amount,
        x: p.x,
        y: p.y,
      });
      damage(sim, target, amount, p.ownerId, p.team);
    }
  }
  // Compact in place, keeping order (deterministic and allocation-free).
  let w = 0;
  for (let i = 0; i < list.length; i++) {
    const p = list[i] as Projectile;
    if (p.alive) list[w++] = p;
  }
  list.length = w;
}
