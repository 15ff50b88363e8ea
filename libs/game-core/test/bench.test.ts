import { describe, expect, test } from 'vitest';
import { benchStep, buildBenchScenario } from '../src/sim/bench.js';

/** Median and 99th percentile of per-step times (ms) after a warm-up. */
function measure(players: number, bots: number, projectiles: number, steps: number) {
  const scenario = benchStep(players, bots, projectiles);
  for (let i = 0; i < 200; i++) scenario.step();
  const times = new Float64Array(steps);
  const cpu = process.cpuUsage();
  for (let i = 0; i < steps; i++) {
    const t = performance.now();
    scenario.step();
    times[i] = performance.now() - t;
  }
  const used = process.cpuUsage(cpu);
  times.sort();
  // Mean CPU time per step is robust to preemption on a shared machine; wall-clock p99 is not.
  const cpuMean = (used.user + used.system) / 1000 / steps;
  return { median: times[steps >> 1] ?? 0, p99: times[Math.floor(steps * 0.99)] ?? 0, cpuMean, scenario };
}

describe('bench scenario', () => {
  test('builds the requested population and keeps projectiles topped up', () => {
    const s = buildBenchScenario({ players: 4, bots: 6, projectiles: 50 });
    for (let i = 0; i < 20; i++) s.step();
    expect(s.sim.characters.filter((c) => !c.isBot)).toHaveLength(4);
    expect(s.sim.characters.filter((c) => c.isBot)).toHaveLength(6);
    expect(s.sim.projectiles.length).toBeGreaterThanOrEqual(45);
  });

  // Timing figures only when asked: `./run bench:server` sets BENCH=1 and runs this file first (CI
  // machines are too noisy for a hard limit in `./run test`).
  test.runIf(process.env.BENCH === '1')(
    '32 players + 32 bots step time',
    () => {
      for (const projectiles of [0, 100, 300]) {
        const { median, p99, cpuMean, scenario } = measure(32, 32, projectiles, 4000);
        const alive = scenario.sim.characters.filter((c) => c.alive).length;
        console.log(
          `32+32 chars (${alive} alive), ${projectiles} projectiles, ${scenario.sim.world.planets.length} planets: median ${median.toFixed(3)} ms, p99 ${p99.toFixed(3)} ms, mean CPU ${cpuMean.toFixed(3)} ms`,
        );
        expect(median).toBeLessThan(2);
      }
    },
    120000,
  );
});
