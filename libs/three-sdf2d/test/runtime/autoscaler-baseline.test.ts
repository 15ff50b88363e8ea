import { describe, expect, it } from 'vitest';
import { QualityAutoscaler } from '../../src/runtime/autoscaler.js';
import type { QualityScales } from '../../src/runtime/quality-ladder.js';
import { defaultModel, frameMs, lcg, simulate } from './frame-model.js';

/**
 * sdf-2d's policy as described in the reference facts (not its code): p90 over windows that start
 * at 500 ms and double up to 10 s; ≥ 35 fps → both scales +0.1, ≤ 25 fps → distance ÷ 1.25 and
 * lights ÷ 1.5, clamped to 0.1–1 and 0.2–1. Returns the number of changes in `seconds`.
 */
function baselineChanges(seconds: number, load: number, seed: number): number {
  const rand = lcg(seed);
  let s: QualityScales = { distanceScale: 0.33, lightsScale: 1 };
  let now = 0;
  let windowStart = 0;
  let interval = 500;
  let samples: number[] = [];
  let changes = 0;
  while (now < seconds * 1000) {
    const ms = frameMs(defaultModel, s, load, 1 + defaultModel.jitter * (2 * rand() - 1));
    now += ms;
    samples.push(ms);
    if (now - windowStart < interval) continue;
    samples.sort((a, b) => a - b);
    const fps = 1000 / (samples[Math.ceil(0.9 * samples.length) - 1] ?? 1);
    const clamp = (v: number, lo: number) => Math.min(1, Math.max(lo, v));
    const before = s;
    if (fps >= 35)
      s = {
        distanceScale: clamp(s.distanceScale + 0.1, 0.1),
        lightsScale: clamp(s.lightsScale + 0.1, 0.2),
      };
    else if (fps <= 25)
      s = {
        distanceScale: clamp(s.distanceScale / 1.25, 0.1),
        lightsScale: clamp(s.lightsScale / 1.5, 0.2),
      };
    if (before.distanceScale !== s.distanceScale || before.lightsScale !== s.lightsScale) {
      changes++;
    }
    samples = [];
    windowStart = now;
    interval = Math.min(10_000, interval * 2);
  }
  return changes;
}

describe('QualityAutoscaler against the sdf-2d baseline policy', () => {
  it('changes quality far less often over ten minutes at loads where the baseline wobbles', () => {
    const rows: string[] = [];
    let baselineTotal = 0;
    let oursTotal = 0;
    for (const load of [0.5, 1, 2, 3, 4, 6]) {
      const seed = Math.round(load * 10);
      const base = baselineChanges(600, load, seed);
      const ours = simulate(new QualityAutoscaler(), 600, () => load, defaultModel, seed).changes.length;
      rows.push(`load ${load}: baseline ${base} changes, ours ${ours}`);
      baselineTotal += base;
      oursTotal += ours;
      expect(ours).toBeLessThanOrEqual(8);
    }
    console.info(rows.join('\n'));
    expect(oursTotal * 4).toBeLessThan(baselineTotal);
  });
});
