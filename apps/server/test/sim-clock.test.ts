import { createSimulation } from '@decla-red/game-core';
import { describe, expect, it, vi } from 'vitest';
import { GameMetrics } from '../src/metrics/metrics.js';
import { MAX_CATCH_UP_MS, SimClock } from '../src/room/sim-clock.js';

describe('SimClock', () => {
  it('gives the same world whatever the timer jitter', () => {
    const steady = createSimulation({ seed: 11, botCount: 6 });
    const jittery = createSimulation({ seed: 11, botCount: 6 });
    const a = new SimClock();
    const b = new SimClock();
    for (let i = 0; i < 120; i++) a.run(steady, 1000 / 60);
    // Same 2 s of wall time in uneven chunks (3–37 ms), as a busy event loop delivers them.
    let left = 120 * (1000 / 60);
    let k = 0;
    while (left > 0) {
      const chunk = Math.min(left, 3 + ((k++ * 7919) % 35));
      b.run(jittery, chunk);
      left -= chunk;
    }
    expect(jittery.tick).toBe(steady.tick);
    expect(b.steps).toBe(a.steps);
    const pos = (sim: typeof steady) => sim.characters.map((c) => [c.x, c.y, c.health]);
    expect(pos(jittery)).toEqual(pos(steady));
  });

  it('drops the backlog of a long stall instead of replaying it, and counts it', () => {
    const sim = createSimulation({ seed: 1 });
    const clock = new SimClock();
    const metrics = new GameMetrics();
    clock.run(sim, 1250, metrics);
    expect(sim.tick).toBe((MAX_CATCH_UP_MS / 1000) * sim.options.stepHz);
    expect(clock.droppedSteps).toBe(200);
    const { stepMs, maxGapMs } = clock.drain();
    expect(stepMs).toHaveLength(sim.tick);
    expect(maxGapMs).toBe(1250);
  });

  it('reports the share of real time spent simulating over each second (tick health)', () => {
    const sim = createSimulation({ seed: 4, botCount: 8 });
    const clock = new SimClock();
    let fake = 0;
    // Each advance "takes" 3 ms of a 10 ms tick: 30 % load, whatever the machine does.
    const spy = vi.spyOn(performance, 'now').mockImplementation(() => fake);
    const advance = sim.advance.bind(sim);
    vi.spyOn(sim, 'advance').mockImplementation((ms: number) => {
      fake += 3;
      return advance(ms);
    });
    expect(clock.loadPercent).toBe(0);
    for (let i = 0; i < 99; i++) clock.run(sim, 10);
    expect(clock.loadPercent).toBe(0); // the first window is not full yet
    clock.run(sim, 10);
    expect(clock.loadPercent).toBe(30);
    spy.mockRestore();
  });

  it('keeps its step samples in a ring: the newest `capacity`, oldest first, fresh after a drain', () => {
    const sim = createSimulation({ seed: 2, botCount: 0 });
    const clock = new SimClock(100);
    let now = 0;
    const spy = vi.spyOn(performance, 'now').mockImplementation(() => now);
    try {
      // 250 single steps whose measured wall time is their own index: 0, 1, 2, …
      const step = 1000 / sim.options.stepHz;
      for (let i = 0; i < 250; i++) {
        const at = now;
        spy.mockImplementationOnce(() => at).mockImplementationOnce(() => at + i);
        clock.run(sim, step);
        now += 1;
      }
    } finally {
      spy.mockRestore();
    }
    const { stepMs } = clock.drain();
    expect(stepMs).toHaveLength(100);
    expect(stepMs[0]).toBe(150);
    expect(stepMs[99]).toBe(249);
    expect(clock.drain().stepMs).toEqual([]);
    expect(clock.steps).toBe(250);
  });
});
