import { describe, expect, it } from 'vitest';
import { runLatencyScenario } from './netcode-harness.js';

describe('prediction and reconciliation under latency', () => {
  it('keeps corrections invisible at 150 ms round trip with ±40 ms jitter', () => {
    const report = runLatencyScenario({ oneWayMs: 75, jitterMs: 40, seed: 11 });
    console.info('netcode 150 ms RTT ±40 ms:', JSON.stringify(report));
    expect(report.patches).toBeGreaterThan(150);
    expect(report.snaps).toBe(0);
    // One CSS pixel is about 2.7 world units on a 1920 px wide 16:9 window.
    expect(report.maxVisibleCorrection).toBeLessThan(2.7);
    expect(report.p95Error).toBeLessThan(60);
    expect(report.restingError).toBeLessThan(3);
  });

  it('stays smooth at 150 ms each way with ±50 ms jitter', () => {
    const report = runLatencyScenario({ oneWayMs: 150, jitterMs: 50, seed: 5 });
    console.info('netcode 300 ms RTT ±50 ms:', JSON.stringify(report));
    expect(report.snaps).toBe(0);
    expect(report.maxVisibleCorrection).toBeLessThan(5.4);
    expect(report.restingError).toBeLessThan(3);
  });

  it('would be caught if reconciliation were off: without feedback the prediction drifts', () => {
    const report = runLatencyScenario({ oneWayMs: 75, jitterMs: 40, seed: 11, predictor: { gain: 0 } });
    const good = runLatencyScenario({ oneWayMs: 75, jitterMs: 40, seed: 11 });
    expect(report.restingError).toBeGreaterThan(good.restingError);
  });
});
