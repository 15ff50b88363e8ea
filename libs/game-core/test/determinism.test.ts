import { describe, expect, test } from 'vitest';
import { inputFrame } from '../src/protocol/messages.js';
import { TEAM_DECLA, TEAM_RED } from '../src/rules/constants.js';
import { createSimulation, type Simulation } from '../src/sim/simulation.js';
import { snapshot } from './helpers.js';

function scripted(seed: number, chunkMs: number, totalMs: number, twist = 0): Simulation {
  const sim = createSimulation({ seed, botCount: 6 });
  sim.addPlayer('a', 'alice', TEAM_DECLA);
  sim.addPlayer('b', 'bob', TEAM_RED);
  for (let t = 0; t < totalMs; t += chunkMs) {
    // Inputs change every 100 ms of simulated time, identically for every chunking.
    if (t % 100 === 0) {
      const k = t / 100 + twist;
      sim.setInput(
        'a',
        inputFrame({ moveX: Math.cos(k), moveY: Math.sin(k), aimX: 1, aimY: k % 3, shoot: k % 2 === 0 }),
      );
      sim.setInput('b', inputFrame({ moveX: -1, moveY: 0.3, aimX: Math.sin(k), aimY: 1, shoot: true }));
    }
    sim.advance(chunkMs);
  }
  return sim;
}

describe('determinism', () => {
  test('same seed and inputs → identical state', () => {
    const a = scripted(11, 100, 3000);
    const b = scripted(11, 100, 3000);
    expect(a.tick).toBe(600);
    expect(snapshot(b)).toBe(snapshot(a));
    expect(a.projectiles.length + a.characters.filter((c) => c.energy < 80).length).toBeGreaterThan(0);
  });

  test('1 ms chunks and 100 ms chunks give identical results', () => {
    const fine = scripted(12, 1, 2000);
    const coarse = scripted(12, 100, 2000);
    expect(fine.tick).toBe(coarse.tick);
    expect(snapshot(fine)).toBe(snapshot(coarse));
  });

  test('fractional chunks accumulate without drift', () => {
    const sim = createSimulation({ seed: 1 });
    for (let i = 0; i < 300; i++) sim.advance(1000 / 60);
    expect(sim.tick).toBe(1000);
  });

  test('a stall longer than maxCatchUpMs is clipped instead of replayed', () => {
    const sim = createSimulation({ seed: 1, maxCatchUpMs: 500 });
    sim.advance(10_000);
    expect(sim.tick).toBe(100);
    sim.advance(2.5);
    sim.advance(2.5);
    expect(sim.tick).toBe(101);
  });

  test('different inputs or seeds diverge', () => {
    expect(snapshot(scripted(13, 100, 1000, 1))).not.toBe(snapshot(scripted(13, 100, 1000)));
    expect(snapshot(scripted(14, 100, 1000))).not.toBe(snapshot(scripted(13, 100, 1000)));
  });
});
