import {
  createSimulation,
  type InputFrame,
  inputFrame,
  leadAim,
  MAX_REWIND_MS,
  muzzleProjectile,
  Rng,
} from '@decla-red/game-core';
import { expect } from 'vitest';
import type { Session } from '../src/room/session.js';
import { type Circle, coverWorld, type Drawn, decodedCircles, drawnAt, inCover } from './cover-client.js';
import { RoomPipeline } from './room-pipeline.js';

/*
 * Cover through the room, deterministically: GameRoom's pipeline on a simulated clock
 * (room-pipeline.ts), 150 ms RTT ± 40 ms of simulated network. In open space a target flies left
 * and right behind a planet of radius ~120 that stands between it and the shooter; the shooter's
 * client draws the target from its decoded patches (100 ms interpolation, plus `viewDelayMs` for a
 * stale or lying client), aims at it with lead and flies its own copy of each shot through the same
 * world to decide whether its screen shows a hit.
 */

export interface Outcome {
  shown: boolean;
  hit: boolean;
  hiddenMs: number;
  /** The rewind the server gave the shot, ms. */
  rewindMs: number;
}

/** The network and the client's claim of one run. */
export interface Link {
  /** One-way delay, ms: `base` ± `jitter` (uniform). */
  base: number;
  jitter: number;
  /** Extra view age the client claims for its n-th shot (a stale, or lying, client). */
  claim: (shot: number) => number;
  /**
   * Round trips the server measures (its own pings, latency-estimate.ts), fed to the shooter's
   * session every 500 ms of simulated time; none = no measurement (the claim is only bounded).
   */
  measured?: () => number;
}

/** One crossing run through the room; an outcome per shot (all of them fire: 200 ms apart). */
export function crossing(
  seed: number,
  viewDelayMs: number,
  maxRewindMs = MAX_REWIND_MS,
  link?: Link,
): Outcome[] {
  const world = coverWorld();
  const room = new RoomPipeline(world, { maxRewindMs });
  const shooter = room.join('S');
  room.join('T');
  const rng = new Rng(seed * 13 + 5);
  const net = link ?? { base: 75, jitter: 40, claim: () => viewDelayMs };
  const delay = () => net.base + (rng.next() * 2 - 1) * net.jitter;
  const session = (room as unknown as { sessions: Map<string, Session> }).sessions.get('S') as Session;
  const rewinds = new Map<number, number>();
  const lane = 560 + rng.next() * 80;
  const turn = 420 + rng.next() * 140;
  let heading = rng.next() < 0.5 ? 1 : -1;
  const S = () => room.sim.byId.get('S');
  const T = () => room.sim.byId.get('T');
  T()?.placeAt(-heading * turn, lane, 0);
  const screen = createSimulation({ seed: 1, botCount: 0, scoreLimit: 1e9 });
  screen.setWorld(world);
  const down: { at: number; tick: number; circles: Circle[] }[] = [];
  const drawn: Drawn[] = [];
  const up: { at: number; frames: InputFrame[] }[] = [];
  const recent: InputFrame[] = [];
  const shots: { p: ReturnType<typeof muzzleProjectile>; shown: boolean }[] = [];
  const hiddenSince = new Map<number, number>();
  let since = -1;
  let lastDown = 0;
  let lastUp = 0;
  let seq = 0;
  let aim = { x: 0, y: 1 };
  let trigger: number | null = null;
  const view = (now: number) => drawnAt(drawn, now - 100 - net.claim(shots.length));
  for (let now = 1; now <= 10_000; now++) {
    if (net.measured && now % 500 === 0) session.latency.add(net.measured());
    while (up.length > 0 && (up[0]?.at ?? 0) <= now)
      room.receive('S', 'input', { frames: up.shift()?.frames });
    S()?.placeAt(0, 0, 0);
    const target = T();
    if (!target) throw new Error('no target');
    if (target.x > turn) heading = -1;
    if (target.x < -turn) heading = 1;
    const dy = Math.max(-1, Math.min(1, (lane - target.y) / 150));
    room.sim.setInput(
      'T',
      inputFrame({
        moveX: heading / Math.hypot(1, dy),
        moveY: dy / Math.hypot(1, dy),
        aimX: 1,
        aimY: 0,
        shoot: false,
      }),
    );
    room.tick();
    const rewound = S()?.rewindTicks;
    if (rewound !== undefined) rewinds.set(room.sim.tick, rewound * 5);
    target.health = 100;
    const head = S()?.head ?? { x: 0, y: 0, r: 50 };
    // The server's truth once per physics step: how long the target has been in cover.
    if (!hiddenSince.has(room.sim.tick)) {
      const hidden = inCover(
        world,
        target.circles.map((c): Circle => [c.x, c.y, c.r]),
        head,
      );
      since = hidden ? (since < 0 ? room.sim.tick : since) : -1;
      hiddenSince.set(room.sim.tick, since);
    }
    if (now % 50 === 0) {
      room.patch();
      const c = shooter.state.characters.get('T');
      if (c) {
        lastDown = Math.max(lastDown, now + delay());
        down.push({ at: lastDown, tick: shooter.state.tick, circles: decodedCircles(c) });
      }
    }
    while (down.length > 0 && (down[0]?.at ?? 0) <= now) {
      const d = down.shift() as (typeof down)[number];
      drawn.push({ stamp: now, tick: d.tick, circles: d.circles });
    }
    const seen = view(now);
    if (seen && now >= 1000 && now < 9000 && now % 200 === 0) {
      const before = view(now - 50) ?? seen;
      const [hx, hy] = seen.circles[0] as Circle;
      const vx = (hx - (before.circles[0]?.[0] ?? hx)) / 0.05;
      const vy = (hy - (before.circles[0]?.[1] ?? hy)) / 0.05;
      aim = leadAim(head, { x: hx, y: hy }, { x: vx, y: vy });
      trigger = seen.tick;
      const p = muzzleProjectile(-1, 'S', 0, head, aim.x, aim.y, 40);
      screen.projectiles.push(p);
      shots.push({ p, shown: false });
    }
    if (now % 5 === 0) {
      screen.advance(5);
      for (const s of shots) {
        if (
          !s.shown &&
          s.p.alive &&
          seen?.circles.some(([x, y, r]) => Math.hypot(x - s.p.x, y - s.p.y) < r + s.p.r)
        ) {
          s.shown = true;
          s.p.alive = false;
        }
      }
    }
    if (now % 25 === 0) {
      const frame = inputFrame({ seq: seq++, aimX: aim.x, aimY: aim.y, shoot: trigger !== null });
      if (seen) frame.viewTick = trigger ?? seen.tick;
      trigger = null;
      recent.push(frame);
      if (recent.length > 3) recent.shift();
      lastUp = Math.max(lastUp, now + delay());
      up.push({ at: lastUp, frames: recent.slice() });
    }
  }
  const fired = shooter.events.filter((e) => e.type === 'shot' && e.shooterId === 'S');
  const hits = new Set(
    shooter.events.flatMap((e) => (e.type === 'hit' && e.shooterId === 'S' ? [e.projectileId] : [])),
  );
  expect(fired).toHaveLength(shots.length);
  return fired.map((e, i) => {
    const tick = (e as { tick: number }).tick;
    const from = hiddenSince.get(tick) ?? -1;
    return {
      shown: shots[i]?.shown ?? false,
      hit: hits.has((e as { projectileId: number }).projectileId),
      hiddenMs: from < 0 ? 0 : (tick - from) * 5,
      rewindMs: rewinds.get(tick) ?? rewinds.get(tick - 1) ?? 0,
    };
  });
}
