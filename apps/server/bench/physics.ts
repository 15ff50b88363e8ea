import { buildBenchScenario } from '@decla-red/game-core';
import { percentile } from './stats.js';

/** One physics configuration and its step times. */
export interface StepResult {
  worldSize: number;
  players: number;
  bots: number;
  projectiles: number;
  medianMs: number;
  p99Ms: number;
  /** Projectiles actually in flight on average (shots add to the kept count). */
  liveProjectiles: number;
}

/** Times `steps` fixed steps of the game-core bench scenario after a warm-up. */
export function timeSteps(
  config: Omit<StepResult, 'medianMs' | 'p99Ms' | 'liveProjectiles'>,
  steps = 1500,
  warmup = 300,
): StepResult {
  const scenario = buildBenchScenario({ ...config, seed: 1 });
  for (let i = 0; i < warmup; i++) scenario.step();
  const times = new Float64Array(steps);
  let projectiles = 0;
  for (let i = 0; i < steps; i++) {
    const t0 = performance.now();
    scenario.step();
    times[i] = performance.now() - t0;
    projectiles += scenario.sim.projectiles.length;
  }
  const list = Array.from(times);
  return {
    ...config,
    medianMs: percentile(list, 50),
    p99Ms: percentile(list, 99),
    liveProjectiles: projectiles / steps,
  };
}

/** The matrix: world size, players, bots and projectiles varied one at a time around 32 + 32. */
export function physicsMatrix(steps = 1500): StepResult[] {
  const base = { worldSize: 8000, players: 32, bots: 32, projectiles: 0 };
  const configs = [
    base,
    { ...base, worldSize: 4000 },
    { ...base, worldSize: 16000 },
    { ...base, players: 8 },
    { ...base, players: 64 },
    { ...base, bots: 0 },
    { ...base, bots: 64 },
    { ...base, projectiles: 100 },
    { ...base, projectiles: 400 },
    // decla.red's production limit in its default scaled world (worldSizeFor(256)), all fighting.
    { worldSize: 22627, players: 32, bots: 224, projectiles: 0 },
  ];
  return configs.map((config) => timeSteps(config, steps));
}
