import {
  createSimulation,
  type InputMessage,
  inputFrame,
  PROJECTILE_SPEED,
  Rng,
  type SimEvent,
  TEAM_DECLA,
} from '@decla-red/game-core';
import { InputPacer } from '../src/connection/pacing.js';
import { emptyFrame, type ProjectileFrame } from '../src/frame/frame.js';
import { CoreStepper } from '../src/prediction/core-stepper.js';
import { Predictor } from '../src/prediction/predictor.js';
import { type ServerProjectile, ShotPredictor } from '../src/prediction/shot-predictor.js';

/** Options of {@link runShotScenario}. */
export interface ShotScenario {
  oneWayMs: number;
  jitterMs: number;
  seed?: number;
  durationMs?: number;
  /** From this time on the server has no energy for the player (every shot is refused). */
  drainFromMs?: number;
  /** Hold the trigger down (auto-fire at the shot interval) instead of tapping every 400 ms. */
  hold?: boolean;
}

/** What the scenario measured. */
export interface ShotReport {
  /** Trigger presses while energy allowed a shot, and how many drew it in that very frame. */
  presses: number;
  shownAtOnce: number;
  /** Shots the server fired and how many of them the client matched to its prediction. */
  serverShots: number;
  matched: number;
  /** Largest per-frame jump of a drawn own shot beyond its own flight (world units). */
  maxVisibleJump: number;
  /** Longest time a refused shot stayed on screen, ms, and how many there were. */
  refusedShownMs: number;
  refused: number;
  /** Predictions the client dropped as refused, whatever the cause (a fired shot is a bug). */
  dropped: number;
  /** The client's refusal deadline at the end, ms. */
  deadlineMs: number;
  /** Predicted minus server energy, a second after the last change. */
  energyError: number;
}

/** The room refreshes projectile positions every this many patches (and on bounces). */
const REFRESH_PATCHES = 4;

interface InFlight<T> {
  at: number;
  value: T;
}

/**
 * A server simulation and a client predicting its shots, over a fake network (in-order delivery,
 * uniform jitter): the client taps the trigger every 400 ms, aiming around; the server plays its
 * input stream and sends 20 Hz patches (projectile positions refreshed every 4th patch and on
 * bounces, like the room) with the events.
 */
export function runShotScenario(s: ShotScenario): ShotReport {
  const duration = s.durationMs ?? 8000;
  const rng = new Rng(s.seed ?? 3);
  const delay = () => s.oneWayMs + (rng.next() * 2 - 1) * s.jitterMs;
  const server = createSimulation({ seed: s.seed ?? 3, botCount: 0, scoreLimit: 1e9 });
  server.addPlayer('p', 'p', TEAM_DECLA);
  // In empty space: no planet to bounce off, no gravity; shots fly straight.
  server.byId.get('p')?.placeAt(server.world.size * 3, server.world.size * 3, 0);
  const stepper = new CoreStepper(server.round.seed, server.options.worldSize, TEAM_DECLA);
  const predictor = new Predictor(stepper);
  const shots = new ShotPredictor();
  const pacer = new InputPacer();
  const up: InFlight<InputMessage>[] = [];
  type Patch = {
    tick: number;
    body: ReturnType<typeof bodyOf>;
    energy: number;
    events: SimEvent[];
    projectiles: Map<string, ServerProjectile>;
  };
  const down: InFlight<Patch>[] = [];
  const bodyOf = () => {
    const c = server.character('p');
    return { x: c?.x ?? 0, y: c?.y ?? 0, vx: c?.vx ?? 0, vy: c?.vy ?? 0, angle: c?.angle ?? 0 };
  };
  let lastUp = 0;
  let lastDown = 0;
  let pending: SimEvent[] = [];
  let patches = 0;
  const projectiles = new Map<string, ServerProjectile>();
  const report: ShotReport = {
    presses: 0,
    shownAtOnce: 0,
    serverShots: 0,
    matched: 0,
    maxVisibleJump: 0,
    refusedShownMs: 0,
    refused: 0,
    dropped: 0,
    deadlineMs: 0,
    energyError: 0,
  };
  const drawnBefore = new Map<string, ProjectileFrame>();
  const refusedIds = new Set<number>();
  const firedAt = new Map<number, number>();
  let aim = { x: 1, y: 0 };
  let trigger = false;
  for (let now = 0; now <= duration; now++) {
    while (up.length > 0 && (up[0] as InFlight<InputMessage>).at <= now)
      server.queueInputs('p', (up.shift() as InFlight<InputMessage>).value.frames);
    if (s.drainFromMs !== undefined && now >= s.drainFromMs) {
      const c = server.byId.get('p');
      if (c) c.energy = 0;
    }
    for (const e of server.advance(1)) {
      pending.push(e);
      if (e.type === 'shot') report.serverShots++;
    }
    if (now % 50 === 0) {
      // The room's projectile sync: positions every 4th patch and when the velocity changed.
      const refresh = patches++ % REFRESH_PATCHES === 0;
      const seen = new Set<string>();
      for (const p of server.projectiles) {
        const id = String(p.id);
        seen.add(id);
        const old = projectiles.get(id);
        const vx = Math.round(p.vx);
        const vy = Math.round(p.vy);
        if (!old || refresh || old.vx !== vx || old.vy !== vy)
          projectiles.set(id, { x: p.x, y: p.y, vx, vy });
      }
      for (const id of [...projectiles.keys()]) if (!seen.has(id)) projectiles.delete(id);
      lastDown = Math.max(lastDown, now + delay());
      const energy = Math.round(server.character('p')?.energy ?? 0);
      down.push({
        at: lastDown,
        value: {
          tick: server.tick,
          body: bodyOf(),
          energy,
          events: pending,
          projectiles: new Map(projectiles),
        },
      });
      pending = [];
    }
    while (down.length > 0 && (down[0] as InFlight<Patch>).at <= now) {
      const patch = (down.shift() as InFlight<Patch>).value;
      shots.onEvents(patch.events, 'p');
      predictor.reconcile(now, patch.body, s.oneWayMs * 2);
      shots.onPatch(
        now,
        patch.tick,
        predictor.active ? stepper : undefined,
        patch.projectiles,
        { energy: patch.energy },
        s.oneWayMs * 2,
      );
    }
    if (now % 16 !== 0) continue;
    // A display frame: tap the trigger every 400 ms (held for one frame), aiming around.
    const firing = now > 500 && now < duration - 1000;
    const press = firing && (s.hold === true || now % 400 === 0);
    if (press) aim = { x: Math.cos(now / 700), y: Math.sin(now / 700) };
    trigger = press;
    const canFire = stepper.energy * 0.5 >= 2;
    const ticksBefore = stepper.sim.tick;
    predictor.advance(now, inputFrame({ aimX: aim.x, aimY: aim.y, shoot: trigger && predictor.active }));
    const fired = shots.step(now, predictor.active ? stepper : undefined, 'p', 0, s.oneWayMs * 2);
    for (const e of fired) {
      if (e.shotId === undefined) continue;
      pacer.fire(e.shotId, Number.NaN);
      firedAt.set(e.shotId, now);
    }
    if (press && predictor.active && canFire) {
      report.presses++;
      if (fired.length > 0) report.shownAtOnce++;
    }
    const message = pacer.offer(now, inputFrame({ aimX: aim.x, aimY: aim.y }));
    if (message) {
      lastUp = Math.max(lastUp, now + delay());
      up.push({ at: lastUp, value: message });
    }
    // Visible jumps: a drawn shot moves by its own flight (whole 5 ms steps of the private
    // simulation) between frames; anything beyond is what corrections added.
    const flight = PROJECTILE_SPEED * (stepper.sim.tick - ticksBefore) * stepper.sim.dt;
    const frame = emptyFrame();
    shots.draw(frame.projectiles);
    for (const p of frame.projectiles) {
      const before = drawnBefore.get(p.id);
      if (before) {
        const moved = Math.hypot(p.x - before.x, p.y - before.y);
        report.maxVisibleJump = Math.max(report.maxVisibleJump, Math.abs(moved - flight));
      }
    }
    drawnBefore.clear();
    for (const p of frame.projectiles) drawnBefore.set(p.id, p);
    for (const [id, at] of firedAt) {
      if (frame.projectiles.some((p) => p.id === `own:${id}`)) continue;
      firedAt.delete(id);
      if (s.drainFromMs !== undefined && at >= s.drainFromMs) {
        refusedIds.add(id);
        report.refusedShownMs = Math.max(report.refusedShownMs, now - at);
      }
    }
  }
  report.matched = shots.matched;
  report.dropped = shots.refused;
  report.deadlineMs = shots.refusalDeadline(s.oneWayMs * 2);
  report.refused = refusedIds.size;
  report.energyError = stepper.energy - (server.character('p')?.energy ?? 0);
  return report;
}
