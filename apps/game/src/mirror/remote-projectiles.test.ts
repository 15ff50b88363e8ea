import {
  type CombatState,
  generateWorld,
  PHYSICS_HZ,
  PoseHistory,
  PROJECTILE_RADIUS,
  PROJECTILE_SPEED,
  Projectile,
  Rng,
  stepProjectiles,
} from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import type { ProjectileFrame } from '../frame/frame.js';
import { type RemoteProjectileEntry, RemoteProjectiles } from './remote-projectiles.js';

/*
 * A server flies one projectile into a planet (it bounces) with game-core's rules; its schema entry
 * changes like the room writes it (float32 position, whole-unit velocity; position only every 100
 * ticks or when the velocity changes). Patches every 10 ticks reach the client 75 ms ± 20 ms later
 * (in order); the client draws 60 frames a second at the tick its snapshot buffer would show.
 */
function scenario(kick = 0) {
  const world = generateWorld(3, 1000);
  const planet = world.planets[0];
  if (!planet) throw new Error('no planet');
  const dt = 1 / PHYSICS_HZ;
  // Start 900 units left of the planet's centre, aimed a little off it: it hits and bounces.
  const p = new Projectile(
    1,
    'them',
    1,
    planet.x - 900,
    planet.y + 30,
    PROJECTILE_SPEED,
    0,
    PROJECTILE_RADIUS,
    40,
  );
  const list = [p];
  const sim: CombatState = {
    world,
    characters: [],
    byId: new Map(),
    projectiles: list,
    scores: [0, 0],
    tick: 0,
    options: { respawnSeconds: 0 },
    history: new PoseHistory(1),
    nextProjectileId: 2,
    emit: () => {},
  };
  const truth: { x: number; y: number }[] = [{ x: p.x, y: p.y }];
  // The same path without the kick: how the drawn one should move from frame to frame.
  const smooth: { x: number; y: number }[] = [{ x: p.x, y: p.y }];
  const entry = { team: 1, x: 0, y: 0, vx: 0, vy: 0, strength: 0 };
  const write = (refresh: boolean) => {
    const vx = Math.round(p.vx);
    const vy = Math.round(p.vy);
    if (!refresh && vx === entry.vx && vy === entry.vy) return;
    Object.assign(entry, {
      x: Math.fround(p.x),
      y: Math.fround(p.y),
      vx,
      vy,
      strength: Math.round(p.strength),
    });
  };
  write(true);
  const inbox: { at: number; tick: number; entry: RemoteProjectileEntry }[] = [];
  const rng = new Rng(7);
  let lastArrival = 0;
  let bounced = false;
  for (let tick = 1; tick <= 360 && p.alive; tick++) {
    const vx = p.vx;
    stepProjectiles(sim, dt);
    if (p.vx !== vx) bounced = true;
    // Something the client cannot know moved the server's projectile (the refresh at 200 shows it).
    if (tick === 160) p.y += kick;
    truth.push({ x: p.x, y: p.y });
    smooth.push({ x: p.x, y: p.y - (tick >= 160 ? kick : 0) });
    if (tick % 10 === 0) {
      write(tick % 100 === 0);
      lastArrival = Math.max(lastArrival, tick * 5 + 75 + (rng.next() * 2 - 1) * 20);
      inbox.push({ at: lastArrival, tick, entry: { ...entry } });
    }
  }
  const client = new RemoteProjectiles(world);
  const out: ProjectileFrame[] = [];
  let maxError = 0;
  let maxJump = 0;
  let staleError = 0;
  let endError = 0;
  let largestCorrection = 0;
  const delivered: { tick: number; entry: RemoteProjectileEntry }[] = [];
  let previous: { x: number; y: number; sx: number; sy: number } | null = null;
  for (let now = 0; now < 360 * 5; now += 1000 / 60) {
    while (inbox[0] && inbox[0].at <= now) {
      const m = inbox.shift();
      if (m) client.onPatch(m.tick, [['1', m.entry]]);
      if (m) delivered.push(m);
    }
    // The snapshot buffer's drawn tick: 100 ms behind the newest patch, which is 75 ms old.
    const viewTick = (now - 175) / 5;
    const lastTick = truth.length - 1;
    if (viewTick < 10 || viewTick > lastTick - 10) continue;
    out.length = 0;
    client.advance(viewTick, 1000 / 60);
    client.draw(out);
    largestCorrection = Math.max(largestCorrection, client.lastError);
    const drawn = out[0];
    if (!drawn) continue;
    const i = Math.floor(viewTick);
    const a = truth[i] as { x: number; y: number };
    const b = truth[Math.min(lastTick, i + 1)] as { x: number; y: number };
    const f = viewTick - i;
    const tx = a.x + (b.x - a.x) * f;
    const ty = a.y + (b.y - a.y) * f;
    maxError = Math.max(maxError, Math.hypot(drawn.x - tx, drawn.y - ty));
    // Drawing the schema's values as they stand (the newest patch at or before the drawn tick).
    const stale = [...delivered].reverse().find((d) => d.tick <= viewTick)?.entry;
    if (stale) staleError = Math.max(staleError, Math.hypot(stale.x - tx, stale.y - ty));
    const sa = smooth[i] as { x: number; y: number };
    const sb = smooth[Math.min(lastTick, i + 1)] as { x: number; y: number };
    const sx = sa.x + (sb.x - sa.x) * f;
    const sy = sa.y + (sb.y - sa.y) * f;
    if (previous) {
      const jump = Math.hypot(
        drawn.x - previous.x - (sx - previous.sx),
        drawn.y - previous.y - (sy - previous.sy),
      );
      maxJump = Math.max(maxJump, jump);
    }
    previous = { x: drawn.x, y: drawn.y, sx, sy };
    endError = Math.hypot(drawn.x - tx, drawn.y - ty);
  }
  return { bounced, maxError, maxJump, staleError, endError, largestCorrection };
}

describe('RemoteProjectiles', () => {
  it('flies a projectile refreshed at 2 Hz smoothly along the server path, through a bounce', () => {
    const report = scenario();
    console.info('remote projectile:', JSON.stringify(report));
    expect(report.bounced).toBe(true);
    // The schema alone lags the projectile by up to half a second of flight.
    expect(report.staleError).toBeGreaterThan(500);
    // One CSS pixel is about 2.7 world units on a 1920 px wide window.
    expect(report.maxError).toBeLessThan(2.7 * 3);
    expect(report.maxJump).toBeLessThan(2.7);
  });

  it('blends a refresh that disagrees with the local flight in over a few frames, never a jump', () => {
    const report = scenario(40);
    console.info('remote projectile, 40-unit disagreement:', JSON.stringify(report));
    expect(report.largestCorrection).toBeGreaterThan(35);
    // 40 units fade with an 80 ms time constant: at most 1 − e^(−16.7/80) ≈ 19 % of it per frame.
    expect(report.maxJump).toBeLessThan(40 * 0.2);
    expect(report.endError).toBeLessThan(1);
  });

  it('a projectile entering view with a position written 0.4 s ago is drawn where it is now', () => {
    const world = generateWorld(3, 1000);
    const client = new RemoteProjectiles(world);
    // Out in empty space: written at tick 60 (mod 65 536 as the schema holds it), first seen in
    // the patch of tick 65 600 (80 ticks = 0.4 s later).
    const entry = { team: 1, x: 5000, y: 5000, vx: PROJECTILE_SPEED, vy: 0, strength: 40, at: 60 };
    client.onPatch(65_536 + 140, [['p', entry]]);
    client.advance(65_536 + 140, 16);
    const out: ProjectileFrame[] = [];
    client.draw(out);
    expect(out).toHaveLength(1);
    // 80 ticks of flight at 2500 u/s: 1000 units on from the written position.
    expect(out[0]?.x).toBeCloseTo(5000 + PROJECTILE_SPEED * 80 * (1 / PHYSICS_HZ), 0);
    expect(client.lastError).toBe(0);
  });

  it('lives until the server removes it: drawn up to the first patch without it', () => {
    const world = generateWorld(3, 1000);
    const client = new RemoteProjectiles(world);
    const entry = { team: 1, x: 5000, y: 5000, vx: PROJECTILE_SPEED, vy: 0, strength: 40, at: 100 };
    client.onPatch(100, [['p', entry]]);
    client.onPatch(110, []);
    const drawnAt = (viewTick: number) => {
      client.advance(viewTick, 16);
      const out: ProjectileFrame[] = [];
      client.draw(out);
      return out.length;
    };
    // Between the last patch that had it (100) and the one that lacks it (110): still drawn.
    expect(drawnAt(105)).toBe(1);
    expect(drawnAt(109.5)).toBe(1);
    expect(drawnAt(110.5)).toBe(0);
    expect(client.size).toBe(0);
  });
});
