import {
  ANGLE_SCALE,
  CharacterState,
  CIRCLE_OFFSET_UNIT,
  createSimulation,
  decodePlanetShape,
  encodePlanetShape,
  GameState,
  ProjectileState,
  planetSdf,
  VELOCITY_UNIT,
  VIEW_MARGIN,
} from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { CADENCE, duePatchMessages, onAnyScreen } from '../src/room/cadence.js';
import {
  compactEvent,
  degrees,
  directionsFor,
  eventsFor,
  inView,
  MAX_NEARBY_EVENTS_PER_PATCH,
} from '../src/room/fanout.js';
import { metadataChanged, roomMetadata } from '../src/room/metadata.js';
import { StateSync, writeCharacter, writeProjectile } from '../src/room/state-sync.js';
import { projectileWanted } from '../src/room/visibility.js';

describe('StateSync', () => {
  it('writes characters on a screen every patch, the rest at the off-screen cadence', () => {
    const sim = createSimulation({ seed: 3, botCount: 6 });
    const state = new GameState();
    const sync = new StateSync(state, sim);
    sync.sync();
    const [near, far] = sim.characters;
    if (!near || !far) throw new Error('no characters');
    const screen = { x: near.x, y: near.y, width: 1000, height: 800 };
    expect(onAnyScreen([screen], near.x, near.y)).toBe(true);
    expect(onAnyScreen([screen], near.x + 720, near.y)).toBe(false);
    // Move the far one off every screen and nudge both; only the one on screen follows at once.
    const moves = (c: typeof near, dx: number) => ((c as { x: number }).x += dx);
    moves(far, near.x + 5000 - far.x);
    sync.sync();
    const farX = () => state.characters.get(far.id)?.x ?? Number.NaN;
    const nearX = () => state.characters.get(near.id)?.x ?? Number.NaN;
    const results: boolean[] = [];
    for (let i = 0; i < CADENCE.offScreenCharacter * 2; i++) {
      moves(near, 3);
      moves(far, 3);
      sync.sync([screen]);
      expect(nearX()).toBeCloseTo(near.x, 2);
      results.push(Math.abs(farX() - far.x) < 0.01);
    }
    // Off screen: written once per cadence period, so within a period it lags, then catches up.
    expect(results.filter(Boolean)).toHaveLength(2);
    expect(results).toContain(false);
    // Without screens (joins, leaves) everything is written.
    moves(far, 3);
    sync.sync();
    expect(farX()).toBeCloseTo(far.x, 2);
  });

  it('sends arrows and the minimap at their cadence', () => {
    const due = Array.from({ length: 40 }, (_, i) => duePatchMessages(i, 20));
    expect(due.filter((d) => d.directions)).toHaveLength(40 / CADENCE.directions);
    expect(due.filter((d) => d.minimap)).toHaveLength(2);
  });

  it('mirrors characters, planets, lamps and the round into the schema', () => {
    const sim = createSimulation({ seed: 3, botCount: 6 });
    const state = new GameState();
    const sync = new StateSync(state, sim);
    expect(sync.sync()).toBe(true);
    expect(state.characters.size).toBe(6);
    expect(state.players.size).toBe(6);
    expect(state.planets.size).toBe(sim.world.planets.length);
    expect(state.lamps.size).toBe(sim.world.lamps.length);
    expect(state.round.seed).toBe(sim.round.seed);
    const first = sim.characters[0];
    if (first) (first as { captures: number }).captures = 3;
    sync.sync();
    expect(state.players.get(first?.id ?? '')?.captures).toBe(3);
    sim.advance(500);
    expect(sync.sync()).toBe(false);
    sim.removePlayer(sim.characters[0]?.id ?? '');
    sync.sync();
    expect(state.characters.size).toBe(5);
    expect(state.players.size).toBe(5);
  });

  it('sends circles in the character frame so clients rebuild them within the quantisation', () => {
    const sim = createSimulation({ seed: 5, botCount: 2 });
    sim.advance(700);
    const c = sim.characters[0];
    if (!c) throw new Error('no character');
    const out = new CharacterState();
    writeCharacter(out, c);
    const angle = out.angle / ANGLE_SCALE;
    const cos = Math.cos(angle);
    const sin = Math.sin(angle);
    const locals: [number, number][] = [
      [out.c0x, out.c0y],
      [out.c1x, out.c1y],
      [out.c2x, out.c2y],
    ];
    locals.forEach(([lx, ly], i) => {
      const wx = out.x + (lx * cos - ly * sin) * CIRCLE_OFFSET_UNIT;
      const wy = out.y + (lx * sin + ly * cos) * CIRCLE_OFFSET_UNIT;
      const circle = c.circles[i as 0 | 1 | 2];
      expect(Math.hypot(wx - circle.x, wy - circle.y)).toBeLessThan(CIRCLE_OFFSET_UNIT + 0.1);
    });
    expect(Math.abs(out.vx * VELOCITY_UNIT - c.vx)).toBeLessThanOrEqual(VELOCITY_UNIT / 2 + 1e-9);
  });

  it('refreshes a projectile only on schedule or when its velocity changes', () => {
    const target = new ProjectileState();
    const flight = {
      id: 1,
      ownerId: 'a',
      team: 0 as const,
      x: 0,
      y: 0,
      vx: 2500,
      vy: 0,
      r: 20,
      strength: 40,
      bounces: 0,
    };
    writeProjectile(target, flight, true);
    writeProjectile(target, { ...flight, x: 125 }, false);
    expect(target.x).toBe(0);
    writeProjectile(target, { ...flight, x: 250, vx: -2250 }, false, 70_000);
    expect(target.x).toBe(250);
    expect(target.vx).toBe(-2250);
    // The position is stamped with the tick it is of (mod 65 536), for a client it enters the view of.
    expect(target.at).toBe(70_000 - 65_536);
    writeProjectile(target, { ...flight, x: 375, vx: -2250 }, false, 70_025);
    expect(target.at).toBe(70_000 - 65_536);
  });

  it('round-trips planet shapes exactly, so the client draws what the server collides with', () => {
    const sim = createSimulation({ seed: 9 });
    const planet = sim.world.planets[1] ?? sim.world.planets[0];
    if (!planet) throw new Error('no planet');
    const decoded = decodePlanetShape(encodePlanetShape(planet));
    for (const [dx, dy] of [
      [0, 0],
      [planet.radius, 0],
      [0, -planet.radius * 1.05],
      [planet.radius * 0.7, planet.radius * 0.7],
    ]) {
      const x = planet.x + (dx ?? 0);
      const y = planet.y + (dy ?? 0);
      expect(planetSdf(decoded, x, y)).toBe(planetSdf(planet, x, y));
    }
    expect(() => decodePlanetShape('{}')).toThrow(/not an encoded planet shape/);
  });
});

describe('fan-out', () => {
  const sim = createSimulation({ seed: 2 });
  const rect = { x: 0, y: 0, width: 1000, height: 1000 };

  it('keeps global events, nearby ones and those about the client itself', () => {
    const events = [
      { type: 'shot', tick: 1, shooterId: 'x', projectileId: 1, x: 100, y: 100, strength: 40 },
      { type: 'shot', tick: 1, shooterId: 'x', projectileId: 2, x: 9000, y: 0, strength: 40 },
      { type: 'hit', tick: 1, projectileId: 3, shooterId: 'x', targetId: 'me', damage: 5, x: 9000, y: 0 },
      { type: 'kill', tick: 1, killerId: 'x', victimId: 'y', team: 0 },
      { type: 'roundEnd', tick: 1, winner: 1, scores: [5, 10] },
    ] as const;
    const kept = eventsFor(sim, events, rect, 'me').map((e) => e.type);
    expect(kept).toEqual(['shot', 'hit', 'kill', 'roundEnd']);
    const edge = (rect.width * VIEW_MARGIN) / 2;
    expect(inView(rect, edge - 1, 0)).toBe(true);
    expect(inView(rect, edge + 1, 0)).toBe(false);
  });

  it('keeps at most the nearest nearby events per patch, never capping own or global ones', () => {
    const shot = (i: number, shooterId = `s${i}`) =>
      ({ type: 'shot', tick: 1, shooterId, projectileId: i, x: i * 10, y: 0, strength: 40 }) as const;
    const crowd = Array.from({ length: MAX_NEARBY_EVENTS_PER_PATCH + 5 }, (_, i) => shot(i + 1));
    const own = shot(400, 'me');
    const kill = { type: 'kill', tick: 1, killerId: 'x', victimId: 'y', team: 0 } as const;
    const kept = eventsFor(sim, [...crowd.reverse(), own, kill], rect, 'me');
    const nearby = kept.filter((e) => e.type === 'shot' && e.shooterId !== 'me');
    expect(nearby).toHaveLength(MAX_NEARBY_EVENTS_PER_PATCH);
    // The nearest to the view centre (x = 10, 20, ...), in their original order.
    expect(nearby.map((e) => (e as { x: number }).x)).toEqual(
      Array.from({ length: MAX_NEARBY_EVENTS_PER_PATCH }, (_, i) => (MAX_NEARBY_EVENTS_PER_PATCH - i) * 10),
    );
    expect(kept).toContain(own);
    expect(kept).toContain(kill);
  });

  it('sends shooter-only fields to the shooter alone', () => {
    const shot = {
      type: 'shot',
      tick: 9,
      shooterId: 'me',
      projectileId: 4,
      x: 1.4,
      y: 2,
      strength: 40,
      shotId: 7,
    } as const;
    const hit = {
      type: 'hit',
      tick: 9,
      projectileId: 4,
      shooterId: 'me',
      targetId: 'you',
      damage: 30.6,
      x: 1,
      y: 2,
    } as const;
    expect(compactEvent(shot, 'me')).toEqual({ ...shot, x: 1 });
    expect(compactEvent(shot, 'other')).toEqual({ type: 'shot', shooterId: 'me', x: 1, y: 2, strength: 40 });
    const { tick: _t, ...ownHit } = hit;
    expect(compactEvent(hit, 'me')).toEqual({ ...ownHit, damage: 31 });
    expect(compactEvent(hit, 'you')).toEqual({
      type: 'hit',
      shooterId: 'me',
      targetId: 'you',
      damage: 31,
      x: 1,
      y: 2,
    });
  });

  it('sends a projectile in the view margin only while it flies towards the screen', () => {
    const screen = { x: 0, y: 0, width: 1000, height: 800 };
    const p = (x: number, y: number, vx: number, vy: number) =>
      ({ id: 1, ownerId: 'x', team: 0, x, y, vx, vy, r: 20, strength: 30, bounces: 0 }) as const;
    expect(projectileWanted(screen, p(0, 0, 2500, 0), false)).toBe(true);
    expect(projectileWanted(screen, p(540, 0, 2500, 0), false)).toBe(false);
    expect(projectileWanted(screen, p(540, 0, -2500, 0), false)).toBe(true);
    expect(projectileWanted(screen, p(-540, 0, -10, 0), false)).toBe(false);
    expect(projectileWanted(screen, p(0, 430, 0, 2500), false)).toBe(false);
    expect(projectileWanted(screen, p(0, -430, 0, 2500), false)).toBe(true);
    // Already sent: kept until it leaves the margin, so it never blinks out mid-flight.
    expect(projectileWanted(screen, p(540, 0, 2500, 0), true)).toBe(true);
  });

  it('splits off-screen directions into allies and enemies in whole degrees', () => {
    expect(degrees(0, 1)).toBe(90);
    expect(degrees(0, -1)).toBe(270);
    const out = directionsFor(
      [
        { id: 'a', team: 0, dx: 1, dy: 0, distance: 5000 },
        { id: 'b', team: 1, dx: -1, dy: 0, distance: 5000 },
      ],
      0,
    );
    expect(out).toEqual({ allies: [0], enemies: [180] });
  });
});

describe('listing', () => {
  it('reports round progress as whole percent of the leading score', () => {
    const meta = roomMetadata({
      name: 'n',
      bots: 2,
      round: 3,
      phase: 'playing',
      scores: [120, 480],
      scoreLimit: 1000,
    });
    expect(meta).toEqual({
      name: 'n',
      bots: 2,
      round: 3,
      phase: 'playing',
      roundProgress: 48,
      reconnecting: 0,
    });
    expect(metadataChanged(meta, { ...meta })).toBe(false);
    expect(metadataChanged(meta, { ...meta, roundProgress: 49 })).toBe(true);
    expect(metadataChanged(meta, { ...meta, reconnecting: 1 })).toBe(true);
  });
});
