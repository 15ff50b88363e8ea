import { type Sample, SnapshotBuffer } from '../src/interpolation/snapshot-buffer.js';
import type { InputFrame } from '../src/protocol/messages.js';
import { inputFrame } from '../src/protocol/messages.js';
import { MAX_REWIND_MS, TEAM_DECLA, TEAM_RED } from '../src/rules/constants.js';
import { leadAim } from '../src/sim/aim.js';
import { muzzleProjectile, stepProjectiles } from '../src/sim/combat.js';
import { Rng } from '../src/sim/prng.js';
import type { Projectile } from '../src/sim/projectile.js';
import { createSimulation, type Simulation } from '../src/sim/simulation.js';
import type { World } from '../src/sim/world.js';
import { body } from './helpers.js';

/*
 * A shooter and a target on a server simulation, the shooter's client behind a fake network
 * (in-order delivery like a WebSocket, uniform jitter). The client draws the target 100 ms in the
 * past from 20 Hz patches with the game client's own SnapshotBuffer, aims at it with lead,
 * and flies its own copy of each shot with game-core's projectile code to decide whether its screen
 * shows a hit. Its input stream (one frame per 25 ms, the last 3 per message, with `viewTick`)
 * goes through the server's InputStream. Deterministic for a seed.
 */

/** Circles of the target as drawn: head, left foot, right foot (x, y, r). */
export type Circles = [number, number, number][];

export interface LagScenario {
  world: World;
  shooterAt: { x: number; y: number };
  targetAt: { x: number; y: number };
  /** Target's walk direction at server time `ms`. */
  targetMove: (ms: number, target: { x: number; y: number }) => { x: number; y: number };
  /** Client times (ms) the shooter pulls the trigger. */
  shots: readonly number[];
  oneWayMs: number;
  jitterMs: number;
  seed: number;
  /** Places the characters differently (e.g. on a planet) after the default placement. */
  setup?: (server: Simulation) => void;
  /** Whether the target is in cover from the shooter (head at `from`); reported per shot. */
  hidden?: (target: Circles, from: { x: number; y: number }) => boolean;
  /** Send `viewTick` (lag compensation on). @defaultValue true */
  compensate?: boolean;
  /**
   * Extra age of the drawn view (ms): a client that interpolates further back than the game's
   * 100 ms, or claims older views than it draws. @defaultValue 0
   */
  viewDelayMs?: number;
  /** Keep the shooter where it was placed (in open space near a planet it would fall). */
  holdShooter?: boolean;
  /** The server's rewind bound (the simulation's `maxRewindMs`). @defaultValue MAX_REWIND_MS */
  maxRewindMs?: number;
  durationMs?: number;
}

export interface ShotOutcome {
  /** Client time the trigger was pulled. */
  at: number;
  screenHit: boolean;
  serverHit: boolean;
  /** Server tick the shot was fired at, and its rewind in ticks. */
  firedTick: number;
  rewind: number;
  /** How long the target had been in cover on the server when the shot was fired (ms; 0: visible). */
  hiddenMs: number;
}

const PATCH_MS = 50;

function circlesOf(sim: Simulation, id: string): Circles {
  return body(sim, id).circles.map((c) => [c.x, c.y, c.r]);
}

/** The target's circles as one snapshot sample (x0, y0, r0, x1, …). */
function sampleOf(circles: Circles): Sample {
  const out: Record<string, number> = {};
  circles.forEach(([x, y, r], k) => {
    out[`x${k}`] = x;
    out[`y${k}`] = y;
    out[`r${k}`] = r;
  });
  return out;
}

/**
 * The target as drawn at client time `now`: the game client's own interpolation (game-core's
 * {@link SnapshotBuffer}, 100 ms in the past, jitter-smoothed stamps), `extraMs` further back.
 */
function view(buffer: SnapshotBuffer, now: number, extraMs = 0): { tick: number; circles: Circles } | null {
  const t = now - extraMs;
  const seen = buffer.sample(t, new Map()).get('T');
  if (!seen) return null;
  const circles: Circles = [0, 1, 2].map((k) => [seen[`x${k}`] ?? 0, seen[`y${k}`] ?? 0, seen[`r${k}`] ?? 0]);
  return { tick: buffer.tickAt(t), circles };
}

/** Runs the scenario; one outcome per shot the server fired. */
export function runLagScenario(s: LagScenario): ShotOutcome[] {
  const rng = new Rng(s.seed);
  const delay = () => s.oneWayMs + (rng.next() * 2 - 1) * s.jitterMs;
  const server = createSimulation({
    seed: 1,
    botCount: 0,
    scoreLimit: 1e9,
    maxRewindMs: s.maxRewindMs ?? MAX_REWIND_MS,
  });
  server.setWorld(s.world);
  server.addPlayer('S', 'S', TEAM_DECLA);
  server.addPlayer('T', 'T', TEAM_RED);
  body(server, 'S').placeAt(s.shooterAt.x, s.shooterAt.y, 0);
  body(server, 'T').placeAt(s.targetAt.x, s.targetAt.y, 0);
  s.setup?.(server);
  // The shooter's screen flies its shots through the same world (no characters there).
  const screen = createSimulation({ seed: 1, botCount: 0, scoreLimit: 1e9 });
  screen.setWorld(s.world);

  const up: { at: number; frames: InputFrame[] }[] = [];
  const down: { at: number; tick: number; circles: Circles }[] = [];
  const buffer = new SnapshotBuffer({ intervalMs: PATCH_MS, stepKeys: ['r0', 'r1', 'r2'] });
  const recent: InputFrame[] = [];
  const screenShots: { projectile: Projectile; shot: number }[] = [];
  const outcomes: { at: number; screenHit: boolean }[] = [];
  const fired: { projectileId: number; tick: number; rewind: number; hiddenMs: number }[] = [];
  let hiddenSince = -1;
  const hits = new Set<number>();
  let lastUp = 0;
  let lastDown = 0;
  let seq = 0;
  let nextShot = 0;
  let trigger = false;
  let triggerView = 0;
  let aim = { x: 0, y: 1 };
  const duration = s.durationMs ?? (s.shots.at(-1) ?? 0) + 2500;

  for (let now = 0; now <= duration; now++) {
    // Server: deliver inputs, move the target, step 1 ms, patch every 50 ms.
    while (up.length > 0 && (up[0]?.at ?? 0) <= now) server.queueInputs('S', up.shift()?.frames ?? []);
    if (s.holdShooter) body(server, 'S').placeAt(s.shooterAt.x, s.shooterAt.y, 0);
    const t = body(server, 'T');
    const move = s.targetMove(now, t);
    server.setInput('T', inputFrame({ moveX: move.x, moveY: move.y, aimX: 1, aimY: 0 }));
    for (const e of server.advance(1)) {
      if (e.type === 'shot' && e.shooterId === 'S') {
        const p = server.projectiles.find((q) => q.id === e.projectileId);
        const hiddenMs = hiddenSince < 0 ? 0 : (e.tick - hiddenSince) * (1000 / server.options.stepHz);
        fired.push({ projectileId: e.projectileId, tick: e.tick, rewind: p?.rewind ?? 0, hiddenMs });
      }
      if (e.type === 'hit' && e.shooterId === 'S' && e.targetId === 'T') hits.add(e.projectileId);
    }
    // The target never dies: every hit is counted, none ends the scene.
    t.health = 100;
    const inCover = s.hidden?.(circlesOf(server, 'T'), body(server, 'S').head) ?? false;
    if (!inCover) hiddenSince = -1;
    else if (hiddenSince < 0) hiddenSince = server.tick;
    if (now % PATCH_MS === 0) {
      lastDown = Math.max(lastDown, now + delay());
      down.push({ at: lastDown, tick: server.tick, circles: circlesOf(server, 'T') });
    }
    // Client: receive patches into the game client's snapshot buffer.
    while (down.length > 0 && (down[0]?.at ?? 0) <= now) {
      const d = down.shift() as (typeof down)[number];
      buffer.push(now, new Map([['T', sampleOf(d.circles)]]), d.tick);
    }
    const extra = s.viewDelayMs ?? 0;
    const seen = view(buffer, now, extra);
    // Trigger pulled: aim at the drawn target's head, leading it by its drawn velocity.
    if (seen && nextShot < s.shots.length && now >= (s.shots[nextShot] ?? 0)) {
      const before = view(buffer, now - 50, extra) ?? seen;
      const head = body(server, 'S').head;
      const [hx, hy] = seen.circles[0] as [number, number, number];
      const vx = (hx - (before.circles[0]?.[0] ?? hx)) / 0.05;
      const vy = (hy - (before.circles[0]?.[1] ?? hy)) / 0.05;
      aim = leadAim(head, { x: hx, y: hy }, { x: vx, y: vy });
      trigger = true;
      triggerView = seen.tick;
      const p = muzzleProjectile(-1, 'S', TEAM_DECLA, head, aim.x, aim.y, 40);
      screen.projectiles.push(p);
      screenShots.push({ projectile: p, shot: outcomes.length });
      outcomes.push({ at: now, screenHit: false });
      nextShot++;
    }
    // The screen's own shots fly on at the physics rate; a hit is an overlap with the target as drawn.
    if (now % 5 === 0) stepProjectiles(screen, 0.005);
    if (seen && now % 5 === 0) {
      for (const { projectile: p, shot } of screenShots) {
        if (!p.alive) continue;
        for (const [cx, cy, r] of seen.circles) {
          if (Math.hypot(cx - p.x, cy - p.y) < r + p.r) {
            (outcomes[shot] as { screenHit: boolean }).screenHit = true;
            p.alive = false;
          }
        }
      }
    }
    // One input frame per 25 ms step; the trigger is held for the step it was pulled in.
    if (now % 25 === 0) {
      const frame: InputFrame = { seq: seq++, moveX: 0, moveY: 0, aimX: aim.x, aimY: aim.y, shoot: trigger };
      // The view of the moment the trigger was pulled, else of now.
      if ((s.compensate ?? true) && seen) frame.viewTick = trigger ? triggerView : seen.tick;
      trigger = false;
      recent.push(frame);
      if (recent.length > 3) recent.shift();
      lastUp = Math.max(lastUp, now + delay());
      up.push({ at: lastUp, frames: recent.slice() });
    }
  }
  return fired.slice(0, outcomes.length).map((f, i) => ({
    at: outcomes[i]?.at ?? 0,
    screenHit: outcomes[i]?.screenHit ?? false,
    serverHit: hits.has(f.projectileId),
    firedTick: f.tick,
    rewind: f.rewind,
    hiddenMs: f.hiddenMs,
  }));
}
