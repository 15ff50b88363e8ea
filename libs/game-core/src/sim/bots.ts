import {
  BOT_AIM_JITTER,
  BOT_CHASE_MIN_DISTANCE,
  BOT_CHASE_SCAN_DISTANCE,
  BOT_DECISION_INTERVAL,
  BOT_FLEE_ANY_DISTANCE,
  BOT_FLEE_ENEMY_DISTANCE,
  BOT_SHOOT_CHANCE,
  BOT_SHOOT_DISTANCE,
  BOT_SHOOT_INTERVAL,
} from '../rules/constants.js';
import type { BotBrain } from './brain.js';
import type { Character } from './character.js';
import type { Rng } from './prng.js';
import type { World } from './world.js';

/** What the bot rules read (a `Simulation` is one); tests pass their own. */
export interface BotState {
  readonly world: Pick<World, 'size' | 'planets'>;
  readonly characters: readonly Character[];
  readonly byId: ReadonlyMap<string, Character>;
  readonly rng: Rng;
}

export type { BotBrain, BotMode } from './brain.js';

/** Preset bot names (clients mark bots by `isBot`, not by the name). */
export const BOT_NAMES: readonly string[] = [
  'Ada',
  'Blaise',
  'Cyril',
  'Dora',
  'Emmy',
  'Felix',
  'Grace',
  'Hedy',
  'Ivan',
  'Juno',
  'Kurt',
  'Lise',
  'Marie',
  'Niels',
  'Olga',
  'Pierre',
  'Quinn',
  'Rosa',
  'Sofia',
  'Tycho',
  'Ursula',
  'Vera',
  'Wolf',
  'Xena',
];

/** A fresh brain; timers are staggered so bots do not all think on the same step. */
export function createBrain(sim: Pick<BotState, 'rng'>): BotBrain {
  return {
    mode: 'wander',
    decideIn: sim.rng.next() * BOT_DECISION_INTERVAL,
    shootIn: sim.rng.next() * BOT_SHOOT_INTERVAL,
    goalX: 0,
    goalY: 0,
    targetId: null,
  };
}

function nearest(sim: BotState, self: Character, enemiesOnly: boolean): { ch: Character; d: number } | null {
  let best: Character | null = null;
  let bestD = Number.POSITIVE_INFINITY;
  for (const o of sim.characters) {
    if (o === self || !o.alive || (enemiesOnly && o.team === self.team)) continue;
    const d = Math.hypot(o.x - self.x, o.y - self.y);
    if (d < bestD) {
      bestD = d;
      best = o;
    }
  }
  return best === null ? null : { ch: best, d: bestD };
}

/** Evaluates the rule table once, top rule first. */
function decide(sim: BotState, ch: Character, brain: BotBrain): void {
  brain.targetId = null;
  if (Math.hypot(ch.x, ch.y) > sim.world.size) {
    brain.mode = 'home';
    brain.goalX = 0;
    brain.goalY = 0;
    return;
  }
  const any = nearest(sim, ch, false);
  const enemy = nearest(sim, ch, true);
  const threat =
    any !== null && any.d < BOT_FLEE_ANY_DISTANCE
      ? any
      : enemy !== null && enemy.d < BOT_FLEE_ENEMY_DISTANCE
        ? enemy
        : null;
  if (threat !== null) {
    brain.mode = 'flee';
    const d = Math.max(threat.d, 1e-6);
    brain.goalX = ch.x + ((ch.x - threat.ch.x) / d) * 1000;
    brain.goalY = ch.y + ((ch.y - threat.ch.y) / d) * 1000;
    return;
  }
  if (enemy !== null && enemy.d > BOT_CHASE_MIN_DISTANCE && enemy.d < BOT_CHASE_SCAN_DISTANCE) {
    brain.mode = 'chase';
    brain.targetId = enemy.ch.id;
    brain.goalX = enemy.ch.x;
    brain.goalY = enemy.ch.y;
    return;
  }
  let planetD = Number.POSITIVE_INFINITY;
  for (const p of sim.world.planets) {
    if (p.owner === ch.team) continue;
    const d = Math.hypot(p.x - ch.x, p.y - ch.y) - p.radius;
    if (d < planetD) {
      planetD = d;
      brain.goalX = p.x;
      brain.goalY = p.y;
    }
  }
  if (planetD < Number.POSITIVE_INFINITY) {
    brain.mode = 'conquer';
    return;
  }
  brain.mode = 'wander';
  const a = sim.rng.next() * Math.PI * 2;
  brain.goalX = ch.x + Math.cos(a) * 1000;
  brain.goalY = ch.y + Math.sin(a) * 1000;
}

/** Considers a shot at the first enemy within 1000, aiming with ±200 jitter, half of the time. */
function considerShot(sim: BotState, ch: Character): void {
  if (sim.rng.next() >= BOT_SHOOT_CHANCE) return;
  for (const o of sim.characters) {
    if (!o.alive || o.team === ch.team) continue;
    if (Math.hypot(o.x - ch.x, o.y - ch.y) > BOT_SHOOT_DISTANCE) continue;
    const tx = o.head.x + (sim.rng.next() * 2 - 1) * BOT_AIM_JITTER;
    const ty = o.head.y + (sim.rng.next() * 2 - 1) * BOT_AIM_JITTER;
    const dx = tx - ch.head.x;
    const dy = ty - ch.head.y;
    const l = Math.hypot(dx, dy);
    if (l > 1e-6) {
      ch.aimX = dx / l;
      ch.aimY = dy / l;
      ch.shootOnce = true;
    }
    return;
  }
}

/** Runs a bot's timers and sets its input for this step. */
export function stepBot(sim: BotState, ch: Character, dt: number): void {
  const brain = ch.bot;
  if (brain === null || !ch.alive) return;
  brain.decideIn -= dt;
  if (brain.decideIn <= 0) {
    brain.decideIn += BOT_DECISION_INTERVAL;
    decide(sim, ch, brain);
  }
  brain.shootIn -= dt;
  if (brain.shootIn <= 0) {
    brain.shootIn += BOT_SHOOT_INTERVAL;
    considerShot(sim, ch);
  }
  if (brain.targetId !== null) {
    const t = sim.byId.get(brain.targetId);
    if (t?.alive) {
      brain.goalX = t.x;
      brain.goalY = t.y;
    }
  }
  const dx = brain.goalX - ch.x;
  const dy = brain.goalY - ch.y;
  const l = Math.hypot(dx, dy);
  ch.moveX = l > 1 ? dx / l : 0;
  ch.moveY = l > 1 ? dy / l : 0;
  ch.shoot = false;
}
