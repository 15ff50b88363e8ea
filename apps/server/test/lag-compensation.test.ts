import type { EventEmitter } from 'node:events';
import {
  ANGLE_SCALE,
  CIRCLE_OFFSET_UNIT,
  createSimulation,
  type InputFrame,
  inputFrame,
  leadAim,
  muzzleProjectile,
  type Projectile,
  Rng,
  type SimEvent,
  SnapshotBuffer,
} from '@decla-red/game-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import type { GameRoom } from '../src/room/GameRoom.js';
import { createGameRoom, join, place, sessionOf, startTestGame, type TestGame } from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame({ botCount: 0 });
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

/** A drawn circle: x, y, radius. */
type Circle = [number, number, number];
interface Patch {
  at: number;
  tick: number;
  circles: Circle[];
}

/**
 * The shooter's screen: patches the fake network has delivered by `now` go into the game client's
 * own interpolation (game-core's SnapshotBuffer, 100 ms in the past), which draws the target.
 */
function screenView(pending: Patch[]) {
  const buffer = new SnapshotBuffer({ stepKeys: ['r0', 'r1', 'r2'] });
  return (now: number): { tick: number; circles: Circle[] } | null => {
    while (pending.length > 0 && (pending[0] as Patch).at <= now) {
      const p = pending.shift() as Patch;
      const sample: Record<string, number> = {};
      for (const [k, [x, y, r]] of p.circles.entries()) {
        sample[`x${k}`] = x;
        sample[`y${k}`] = y;
        sample[`r${k}`] = r;
      }
      buffer.push(p.at, new Map([['T', sample]]), p.tick);
    }
    const seen = buffer.sample(now, new Map()).get('T');
    if (!seen) return null;
    const circles = [0, 1, 2].map(
      (k): Circle => [seen[`x${k}`] ?? 0, seen[`y${k}`] ?? 0, seen[`r${k}`] ?? 0],
    );
    return { tick: buffer.tickAt(now), circles };
  };
}

/**
 * Delivers the pongs of a client's server-side socket after `delay` each way, so the server's own
 * pings (latency-estimate.ts) cross the same simulated network as its patches and inputs.
 */
function delayPongs(room: GameRoom, sessionId: string, delay: () => number): void {
  const client = room.clients.find((c) => c.sessionId === sessionId);
  const ws = client?.ref as unknown as EventEmitter | undefined;
  if (!ws) throw new Error('no server-side socket');
  const emit = ws.emit.bind(ws);
  ws.emit = (event: string | symbol, ...args: unknown[]) => {
    if (event !== 'pong') return emit(event, ...args);
    setTimeout(() => emit(event, ...args), delay() + delay());
    return true;
  };
  // Forget what was measured before the delay was in place.
  sessionOf(room, sessionId).latency.samples = 0;
}

/**
 * One run of the harness: a shooter behind 150 ms RTT ± 40 ms (its pings too) fires at a randomly
 * flying target for `seconds`; with `rewind` off its frames carry no `viewTick` (no lag compensation).
 */
async function agreement(rewind: boolean, seconds: number) {
  const room = await createGameRoom();
  const shooter = await join(t, room, { playerName: 'shooter' });
  const target = await join(t, room, { playerName: 'target' });
  const sid = shooter.client.sessionId;
  const tid = target.client.sessionId;
  // Far out in empty space, 600 units apart; the target flies at random and never dies.
  const home = { x: room.sim.world.size * 3, y: room.sim.world.size * 3 };
  place(room.sim, sid, home.x, home.y);
  place(room.sim, tid, home.x, home.y + 600);
  const log: SimEvent[] = [];
  const emit = room.sim.emit.bind(room.sim);
  room.sim.emit = (e) => {
    log.push(e);
    emit(e);
  };
  const rng = new Rng(5);
  const delay = () => 75 + (rng.next() * 2 - 1) * 40;
  const pingRng = new Rng(11);
  delayPongs(room, sid, () => 75 + (pingRng.next() * 2 - 1) * 40);
  let change = 0;
  const steer = setInterval(() => {
    const tb = room.sim.byId.get(tid);
    if (!tb) return;
    tb.health = 100;
    const now = performance.now();
    if (now < change) return;
    change = now + 300 + rng.next() * 600;
    const far = Math.hypot(tb.x - home.x, tb.y - home.y - 600) > 350;
    const a = far ? Math.atan2(home.y + 600 - tb.y, home.x - tb.x) : rng.next() * Math.PI * 2;
    const speed = 0.4 + rng.next() * 0.5;
    room.sim.setInput(
      tid,
      inputFrame({
        moveX: Math.cos(a) * speed,
        moveY: Math.sin(a) * speed,
        aimX: 1,
        aimY: 0,
        shoot: false,
      }),
    );
  }, 10);

  // Downlink: each patch becomes visible after its delay, in order.
  const patches: Patch[] = [];
  const view = screenView(patches);
  let lastDown = 0;
  shooter.client.onStateChange((state) => {
    const c = state.characters.get(tid);
    if (!c) return;
    const angle = c.angle / ANGLE_SCALE;
    const cos = Math.cos(angle);
    const sin = Math.sin(angle);
    const world = (lx: number, ly: number, r: number): Circle => {
      const u = CIRCLE_OFFSET_UNIT;
      return [c.x + lx * u * cos - ly * u * sin, c.y + lx * u * sin + ly * u * cos, r];
    };
    lastDown = Math.max(lastDown, performance.now() + delay());
    patches.push({
      at: lastDown,
      tick: state.tick,
      circles: [world(c.c0x, c.c0y, 50), world(c.c1x, c.c1y, 20), world(c.c2x, c.c2y, 20)],
    });
  });

  // The shooter's screen: its own copy of each shot, flown by game-core through the same (empty) space.
  const screen = createSimulation({ seed: 1, botCount: 0, scoreLimit: 1e9 });
  const shots: { p: Projectile; shown: boolean; at: number }[] = [];
  // When the test's own timers were starved (a loaded CI machine runs other test files beside this
  // one), its "screen" and its input pacing are wrong, not the netcode: such shots are left out.
  const stalls: number[] = [];
  let lastLoop = performance.now();
  let lastSend = performance.now();
  const recent: InputFrame[] = [];
  let lastUp = 0;
  let seq = 0;
  let trigger: { aimX: number; aimY: number; tick: number } | null = null;
  let aim = { x: 0, y: 1 };
  let nextShot = performance.now() + 1500;
  let lastScreen = performance.now();
  const start = performance.now();
  await new Promise<void>((resolve) => {
    const loop = setInterval(() => {
      const now = performance.now();
      if (now - lastLoop > 20) stalls.push(now);
      lastLoop = now;
      const seen = view(now);
      const head = room.sim.byId.get(sid)?.head;
      if (seen && head && now >= nextShot && now - start < seconds * 1000) {
        nextShot = now + 250;
        const before = view(now - 50) ?? seen;
        const [hx, hy] = seen.circles[0] as Circle;
        const vx = (hx - (before.circles[0]?.[0] ?? hx)) / 0.05;
        const vy = (hy - (before.circles[0]?.[1] ?? hy)) / 0.05;
        aim = leadAim(head, { x: hx, y: hy }, { x: vx, y: vy });
        trigger = { aimX: aim.x, aimY: aim.y, tick: seen.tick };
        const p = muzzleProjectile(-1, sid, 0, head, aim.x, aim.y, 40);
        screen.projectiles.push(p);
        shots.push({ p, shown: false, at: now });
      }
      // Fly the screen's shots in 5 ms steps; a hit is an overlap with the target as drawn.
      while (now - lastScreen >= 5) {
        lastScreen += 5;
        for (const p of screen.projectiles) {
          p.x += p.vx * 0.005;
          p.y += p.vy * 0.005;
        }
        const drawn = view(lastScreen);
        for (const s of shots) {
          if (s.shown || !drawn || !head) continue;
          if (Math.hypot(s.p.x - head.x, s.p.y - head.y) > 2000) continue;
          if (drawn.circles.some(([cx, cy, r]) => Math.hypot(cx - s.p.x, cy - s.p.y) < r + s.p.r))
            s.shown = true;
        }
      }
      if (now - start > seconds * 1000 + 1500) {
        clearInterval(loop);
        resolve();
      }
    }, 2);
    // One frame per 25 ms input step, the last 3 per message, each delayed in order.
    const sender = setInterval(() => {
      const now = performance.now();
      if (now - lastSend > 50) stalls.push(now);
      lastSend = now;
      const seen = view(now);
      const frame = inputFrame({ seq: seq++, aimX: aim.x, aimY: aim.y, shoot: trigger !== null });
      const tick = trigger?.tick ?? seen?.tick;
      if (tick !== undefined && rewind) frame.viewTick = tick;
      trigger = null;
      recent.push(frame);
      if (recent.length > 3) recent.shift();
      const message = { frames: recent.slice() };
      lastUp = Math.max(lastUp, now + delay());
      setTimeout(() => shooter.client.send('input', message), lastUp - now);
      if (now - start > seconds * 1000 + 1000) clearInterval(sender);
    }, 25);
  });
  clearInterval(steer);
  const fired = log.filter(
    (e): e is Extract<SimEvent, { type: 'shot' }> => e.type === 'shot' && e.shooterId === sid,
  );
  const hit = new Set(
    log
      .filter((e) => e.type === 'hit' && e.shooterId === sid)
      .map((e) => (e as { projectileId: number }).projectileId),
  );
  const starved = (at: number) => stalls.some((s) => s > at - 300 && s < at + 1200);
  const pairs = shots.slice(0, fired.length).map((s, i) => ({
    shown: s.shown,
    starved: starved(s.at),
    hit: hit.has(fired[i]?.projectileId ?? -1),
  }));
  const shown = pairs.filter((p) => p.shown && !p.starved);
  const agreed = shown.filter((p) => p.hit).length;
  await shooter.client.leave();
  await target.client.leave();
  return {
    agreed,
    shown: shown.length,
    fired: fired.length,
    shots: shots.length,
    leftOut: pairs.filter((p) => p.starved).length,
    stalls: stalls.length,
  };
}

describe('lag compensation through the room', () => {
  it('at 150 ms RTT ± 40 ms (pings too), rewound shots confirm ≥ 80 % of shown hits and beat the no-rewind baseline of the same run', async () => {
    const withRewind = await agreement(true, 20);
    const without = await agreement(false, 20);
    const rate = (r: typeof withRewind) => r.agreed / Math.max(1, r.shown);
    const line = (r: typeof withRewind) =>
      `${r.agreed}/${r.shown} (${(100 * rate(r)).toFixed(1)} %), ${r.fired}/${r.shots} fired, ${r.leftOut} left out (${r.stalls} stalls)`;
    console.info(
      `lag compensation through the room at 150 ms RTT ± 40 ms: rewind ${line(withRewind)}; no rewind ${line(without)}`,
    );
    for (const r of [withRewind, without]) {
      expect(r.fired).toBe(r.shots);
      expect(r.shown).toBeGreaterThan(10);
    }
    // Real sockets and timers: nearly every shot here lags past the 250 ms bound by 0–80 ms, so quiet
    // runs give 87–100 % and one under heavy load fell below 85 %; the ≥ 95 % figure is asserted by
    // the deterministic harness in libs/game-core/test/lag-compensation.test.ts. The server's own
    // latency window (latency-estimate.ts) must not cost honest shots: the figure stays ≥ 80 % and
    // well above the same harness without rewind.
    expect(rate(withRewind)).toBeGreaterThanOrEqual(0.8);
    expect(rate(withRewind)).toBeGreaterThan(rate(without) + 0.1);
  }, 90_000);
});
