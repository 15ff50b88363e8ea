import { describe, expect, it } from 'vitest';
import { QualityAutoscaler, type QualityAutoscalerEventMap } from '../../src/runtime/autoscaler.js';
import { createQualityLadder, type QualityScales, relativeCost } from '../../src/runtime/quality-ladder.js';
import { modelFps, reversals, Simulation, simulate } from './frame-model.js';

/** The level is right: meets the low bound, and does not leave a passing level above unused. */
function expectSettled(a: QualityAutoscaler, load: number): void {
  const top = a.ladder.length - 1;
  const level = a.level;
  const low = a.targetFps - a.tolerance;
  const high = a.targetFps + a.tolerance;
  expect(modelFps(a, level, load, true), `level ${level} too slow`).toBeGreaterThanOrEqual(low * 0.95);
  const wasteful =
    level < top &&
    modelFps(a, level, load, false) >= high * 1.1 &&
    modelFps(a, level + 1, load, true) >= low * 1.1;
  expect(wasteful, `level ${level} leaves headroom`).toBe(false);
}

describe('createQualityLadder', () => {
  it('follows sdf-2d: starts at 0.33 / 1, spans the clamps, gets dearer each level', () => {
    const { ladder, startLevel } = createQualityLadder();
    expect(ladder[startLevel]).toEqual({ distanceScale: 0.33, lightsScale: 1 });
    expect(ladder[0]).toEqual({ distanceScale: 0.1, lightsScale: 0.2 });
    expect(ladder[ladder.length - 1]).toEqual({ distanceScale: 1, lightsScale: 1 });
    for (let i = 1; i < ladder.length; i++) {
      expect(relativeCost(ladder[i] as never)).toBeGreaterThan(relativeCost(ladder[i - 1] as never));
    }
  });
});

describe('QualityAutoscaler', () => {
  it('applies the start scales and then converges under a constant heavy load', () => {
    const applied: unknown[] = [];
    const a = new QualityAutoscaler({ apply: (s) => applied.push(s) });
    expect(applied).toEqual([{ distanceScale: 0.33, lightsScale: 1 }]);
    const run = simulate(a, 30, () => 1);
    expect(run.changes.length).toBeGreaterThan(0);
    expect(run.changes.at(-1)?.t ?? 99).toBeLessThan(10);
    expectSettled(a, 1);
    expect(applied.at(-1)).toEqual(a.scales);
  });

  it.each([0.25, 0.5, 1, 2, 4, 8])('does not oscillate over ten minutes at load %f', (load) => {
    const a = new QualityAutoscaler();
    const start = a.level;
    const run = simulate(a, 600, () => load, undefined, Math.round(load * 100));
    expectSettled(a, load);
    expect(reversals(run.changes, start)).toBeLessThanOrEqual(2);
    // Every change after the first 15 s would be a wobble.
    expect(run.changes.filter((c) => c.t > 15)).toEqual([]);
  });

  it('climbs back quickly when the load drops, and drops quickly when it rises', () => {
    const a = new QualityAutoscaler();
    const sim = new Simulation(a);
    sim.run(60, () => 2);
    expectSettled(a, 2);
    const heavyLevel = a.level;
    const dropAt = sim.nowMs / 1000;
    const drop = sim.run(8, () => 0.2);
    expectSettled(a, 0.2);
    // Settled within 4 s of the drop (the last change), not after the 10 s windows of sdf-2d.
    expect((drop.changes.at(-1)?.t ?? 99) - dropAt).toBeLessThan(4);
    expect(a.level).toBeGreaterThan(heavyLevel);
    expect(drop.changes.some((c) => c.reason === 'load-dropped')).toBe(true);
    const rise = sim.run(3, () => 3);
    expectSettled(a, 3);
    expect(rise.changes.length).toBeGreaterThan(0);
    // At most one probe of an untried level on the way down.
    expect(rise.changes.filter((c) => c.reason !== 'too-slow').length).toBeLessThanOrEqual(1);
    // And back again: the memory of the failures under load 3 must not pin it down.
    sim.run(8, () => 0.2);
    expectSettled(a, 0.2);
  });

  it('can be switched off and on', () => {
    const changes: number[] = [];
    const applied: unknown[] = [];
    const a = new QualityAutoscaler({ enabled: false, apply: (s) => applied.push(s) });
    a.addEventListener('change', (e) => changes.push(e.level));
    const start = a.level;
    simulate(a, 20, () => 4);
    expect(a.level).toBe(start);
    expect(changes).toEqual([]);
    expect(applied).toHaveLength(1);
    expect(a.lastMeasurement?.fps).toBeLessThan(20); // still measuring
    a.enabled = true;
    simulate(a, 10, () => 4);
    expect(changes.length).toBeGreaterThan(0);
    expectSettled(a, 4);
  });

  it('honours a configurable target and reports decisions as events', () => {
    const a = new QualityAutoscaler({ targetFps: 50, tolerance: 5 });
    const seen: Array<QualityAutoscalerEventMap['change']> = [];
    let measures = 0;
    a.addEventListener('change', (e) => seen.push(e));
    a.addEventListener('measure', () => measures++);
    simulate(a, 30, () => 0.5);
    expectSettled(a, 0.5);
    expect(measures).toBeGreaterThan(seen.length);
    for (const e of seen) {
      expect(e.scales).toEqual(a.ladder[e.level]);
      expect(e.level).not.toBe(e.previousLevel);
      expect(Number.isFinite(e.fps)).toBe(true);
      expect(['too-slow', 'headroom', 'load-dropped']).toContain(e.reason);
    }
  });

  it('makes its first decision after about 500 ms, ignores stalls and discarded windows', () => {
    const a = new QualityAutoscaler();
    const times: number[] = [];
    let now = 0;
    a.addEventListener('change', () => times.push(now));
    for (let i = 0; i < 40; i++) {
      now += 100; // 10 fps: far too slow
      a.addFrame(100, now);
    }
    expect(times[0]).toBe(700); // two settle frames, then a 500 ms window
    const level = a.level;
    a.discardWindow();
    now += 30_000;
    a.addFrame(5, now); // a single frame after a hidden tab decides nothing
    expect(a.level).toBe(level);
  });

  it('setLevel jumps and emits a manual change', () => {
    const a = new QualityAutoscaler();
    const reasons: string[] = [];
    a.addEventListener('change', (e) => reasons.push(e.reason));
    a.setLevel(0);
    expect(a.scales).toEqual({ distanceScale: 0.1, lightsScale: 0.2 });
    a.setLevel(99);
    expect(a.level).toBe(a.ladder.length - 1);
    expect(reasons).toEqual(['manual', 'manual']);
  });

  it('setLadder swaps the levels, applies the new level even at the same index, and rejects an empty ladder', () => {
    const applied: QualityScales[] = [];
    const a = new QualityAutoscaler({ apply: (s) => applied.push(s) });
    const level = a.level;
    const { ladder } = createQualityLadder({ giProbeSpacing: { start: 6 } });
    a.setLadder(ladder, level);
    expect(a.ladder).toBe(ladder);
    expect(a.level).toBe(level);
    expect(applied.at(-1)).toBe(ladder[level]);
    expect(applied.at(-1)?.giProbeSpacing).toBeGreaterThan(0);
    a.setLadder(ladder, 999);
    expect(a.level).toBe(ladder.length - 1);
    expect(() => a.setLadder([], 0)).toThrow(/non-empty ladder/);
  });
});

describe('QualityAutoscaler behind vsync', () => {
  it('retries a failed level above a vsync-capped one on a doubling timer', () => {
    const ladder = [
      { distanceScale: 0.5, lightsScale: 0.5 },
      { distanceScale: 1, lightsScale: 1 },
    ];
    const a = new QualityAutoscaler({ ladder, startLevel: 1 });
    const probes: number[] = [];
    let now = 0;
    a.addEventListener('change', (e) => {
      if (e.level === 1) probes.push(now);
    });
    while (now < 120_000) {
      const ms = a.level === 0 ? 1000 / 60 : 50; // capped at 60 fps / 20 fps
      now += ms;
      a.addFrame(ms, now);
    }
    expect(a.level).toBe(0);
    expect(probes.length).toBeGreaterThanOrEqual(3);
    expect(probes.length).toBeLessThanOrEqual(6);
    const gaps = probes.slice(1).map((t, i) => t - (probes[i] ?? 0));
    for (let i = 1; i < gaps.length; i++) expect(gaps[i] ?? 0).toBeGreaterThan((gaps[i - 1] ?? 0) * 1.5);
  });
});

describe('FrameWindow', () => {
  it('drops isolated stalls from the percentile but not a real slowdown', async () => {
    const { FrameWindow } = await import('../../src/runtime/frame-window.js');
    const w = new FrameWindow();
    let now = 0;
    for (const ms of [1300, 600, 90, 88, 91, 87, 90, 89, 92, 88, 90]) {
      now += ms;
      w.add(ms, now);
    }
    expect(w.percentile(0.9)).toBe(92); // the largest of the nine ordinary frames
    const slow = new FrameWindow();
    for (const ms of [20, 20, 20, 200, 200, 200, 200, 200]) {
      now += ms;
      slow.add(ms, now);
    }
    expect(slow.percentile(0.9)).toBe(200);
  });
});
