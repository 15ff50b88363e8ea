import { describe, expect, it } from 'vitest';
import { inputFrame } from '../src/protocol/messages.js';
import { MAX_REWIND_MS, PHYSICS_HZ } from '../src/rules/constants.js';
import type { SimEvent } from '../src/sim/events.js';
import { PoseHistory } from '../src/sim/history.js';
import { Rng } from '../src/sim/prng.js';
import { createSimulation } from '../src/sim/simulation.js';
import { body, customWorld, regularPlanet } from './helpers.js';
import { type LagScenario, runLagScenario } from './lag-harness.js';
import { agreement, NETWORK } from './lag-scenarios.js';

describe('PoseHistory', () => {
  it('holds every living character for its capacity in ticks, and nothing older or dead', () => {
    const sim = createSimulation({ seed: 2, botCount: 2 });
    expect(sim.history.capacity * (1000 / PHYSICS_HZ)).toBeGreaterThanOrEqual(MAX_REWIND_MS);
    const history = new PoseHistory(10);
    const out = new Float64Array(6);
    const heads: number[] = [];
    for (let i = 0; i < 30; i++) {
      sim.step();
      history.record(sim.tick, sim.characters);
      heads.push(sim.characters[0]?.head.x ?? 0);
    }
    const id = sim.characters[0]?.id ?? '';
    expect(history.at(id, sim.tick - 9, out)).toBe(true);
    expect(out[0]).toBe(heads.at(-10));
    expect(history.at(id, sim.tick - 10, out)).toBe(false);
    expect(history.at(id, sim.tick + 1, out)).toBe(false);
    const dead = sim.byId.get(id);
    if (dead) {
      dead.alive = false;
      dead.respawnIn = 5;
    }
    sim.step();
    history.record(sim.tick, sim.characters);
    expect(history.at(id, sim.tick, out)).toBe(false);
  });
});

describe('rewound shots', () => {
  /** A shooter and a target 250 units above it; 220 ms ago the target was there, now it is 90+ right. */
  function duel() {
    const sim = createSimulation({ seed: 4, botCount: 0, scoreLimit: 1e9 });
    sim.setWorld(customWorld([regularPlanet(0, 50_000, 50_000, 500, 32)]));
    sim.addPlayer('S', 'S', 0);
    sim.addPlayer('T', 'T', 1);
    body(sim, 'S').placeAt(0, 0, 0);
    body(sim, 'T').placeAt(0, 250, 0);
    sim.advance(100);
    const seenAt = sim.tick;
    // Still for the shot's flight in the shooter's view, then off to the right.
    sim.advance(60);
    sim.setInput('T', inputFrame({ moveX: 1, moveY: 0, aimX: 1, aimY: 0, shoot: false }));
    sim.advance(160);
    return { sim, seenAt };
  }
  const hitsOn = (events: readonly SimEvent[]) =>
    events.filter((e) => e.type === 'hit' && e.targetId === 'T').length;

  it('meet the target where the shooter saw it, not where it is now', () => {
    const { sim, seenAt } = duel();
    expect(body(sim, 'T').x).toBeGreaterThan(90);
    // Aimed straight up, at where the target was 220 ms ago.
    sim.setInput('S', inputFrame({ moveX: 0, moveY: 0, aimX: 0, aimY: 1, shoot: true, viewTick: seenAt }));
    expect(body(sim, 'S').rewindTicks).toBe(sim.tick - seenAt);
    expect(hitsOn(sim.advance(400))).toBe(1);
  });

  it('without a view tick the same shot misses (the target has moved on)', () => {
    const { sim } = duel();
    sim.setInput('S', inputFrame({ moveX: 0, moveY: 0, aimX: 0, aimY: 1, shoot: true }));
    expect(hitsOn(sim.advance(400))).toBe(0);
  });

  it('stop at cover: a rewound shot at a target behind a planet hits the planet, and hits without it', () => {
    const shoot = (cover: boolean) => {
      const sim = createSimulation({ seed: 4, botCount: 0, scoreLimit: 1e9 });
      const far = regularPlanet(0, 50_000, 50_000, 500, 32);
      sim.setWorld(customWorld(cover ? [far, regularPlanet(1, 0, 300, 120, 64)] : [far]));
      sim.addPlayer('S', 'S', 0);
      sim.addPlayer('T', 'T', 1);
      body(sim, 'S').placeAt(0, 0, 0);
      body(sim, 'T').placeAt(0, 600, 0);
      sim.advance(20);
      const seenAt = sim.tick;
      sim.advance(150);
      // Aimed at where the target stood 150 ms ago, straight through the planet when there is one.
      const head = body(sim, 'S').head;
      const aim = { x: -head.x, y: 600 - head.y };
      const len = Math.hypot(aim.x, aim.y);
      sim.setInput(
        'S',
        inputFrame({
          moveX: 0,
          moveY: 0,
          aimX: aim.x / len,
          aimY: aim.y / len,
          shoot: true,
          viewTick: seenAt,
        }),
      );
      expect(body(sim, 'S').rewindTicks).toBe(sim.tick - seenAt);
      return hitsOn(sim.advance(400));
    };
    expect(shoot(true)).toBe(0);
    expect(shoot(false)).toBeGreaterThan(0);
  });

  it('rewind at most MAX_REWIND_MS, whatever the view tick claims', () => {
    const { sim } = duel();
    sim.setInput('S', inputFrame({ moveX: 0, moveY: 0, aimX: 0, aimY: 1, shoot: true, viewTick: 0 }));
    expect(body(sim, 'S').rewindTicks).toBe(sim.maxRewindTicks);
    expect(sim.maxRewindTicks).toBe((MAX_REWIND_MS / 1000) * PHYSICS_HZ);
    // A view from the future is no rewind.
    sim.setInput(
      'S',
      inputFrame({ moveX: 0, moveY: 0, aimX: 0, aimY: 1, shoot: true, viewTick: sim.tick + 100 }),
    );
    expect(body(sim, 'S').rewindTicks).toBe(0);
  });
});

/** Open space (the only planet far away), a target flying at random around 700 units ahead. */
function openField(seed: number, compensate = true): LagScenario {
  const rng = new Rng(seed * 7 + 1);
  let change = 0;
  let dir = { x: 0, y: 0 };
  const shots: number[] = [];
  for (let t = 1000; t < 25_000; t += 450) shots.push(t);
  return {
    world: customWorld([regularPlanet(0, 50_000, 50_000, 500, 32)]),
    shooterAt: { x: 0, y: 0 },
    targetAt: { x: 0, y: 700 },
    targetMove: (ms, at) => {
      if (ms >= change) {
        const a = rng.next() * Math.PI * 2;
        const speed = rng.next() < 0.2 ? 0 : 0.4 + rng.next() * 0.6;
        // Back toward the middle when far out, so the duel stays at 300–1100 units.
        const home = Math.hypot(at.x, at.y - 700) > 400 ? Math.atan2(700 - at.y, -at.x) : a;
        dir = { x: Math.cos(home) * speed, y: Math.sin(home) * speed };
        change = ms + 300 + rng.next() * 600;
      }
      return dir;
    },
    shots,
    seed,
    compensate,
    ...NETWORK,
  };
}

describe('lag compensation at 150 ms round trip ± 40 ms jitter', () => {
  it('hits ≥ 95 % of the shots whose screen showed a hit on an interpolated enemy', () => {
    const outcomes = [1, 2, 3, 4].flatMap((seed) => runLagScenario(openField(seed)));
    const open = agreement(outcomes);
    const rewinds = outcomes.map((o) => o.rewind * (1000 / PHYSICS_HZ)).sort((a, b) => a - b);
    console.info(
      `lag compensation, open field: ${open.agreed}/${open.shown} shown hits confirmed ` +
        `(${(open.rate * 100).toFixed(1)} %), ${open.shots} shots; rewind p50 ` +
        `${rewinds[Math.floor(rewinds.length / 2)]} ms, p05 ${rewinds[Math.floor(rewinds.length * 0.05)]} p95 ${rewinds[Math.floor(rewinds.length * 0.95)]} max ${rewinds.at(-1)} ms`,
    );
    expect(open.shown).toBeGreaterThan(100);
    expect(open.rate).toBeGreaterThanOrEqual(0.95);
    expect(rewinds.at(-1)).toBeLessThanOrEqual(MAX_REWIND_MS);
  }, 60_000);

  it('would be caught if hits were decided where the target is now: far fewer shown hits confirmed', () => {
    const outcomes = [1, 2].flatMap((seed) => runLagScenario(openField(seed, false)));
    const off = agreement(outcomes);
    console.info(`without compensation: ${off.agreed}/${off.shown} (${(off.rate * 100).toFixed(1)} %)`);
    expect(off.rate).toBeLessThan(0.8);
  }, 60_000);
});
