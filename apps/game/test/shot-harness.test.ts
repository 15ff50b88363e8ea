import { describe, expect, it } from 'vitest';
import { runShotScenario } from './shot-harness.js';

describe('predicted own shots at 150 ms round trip ± 40 ms jitter', () => {
  it('draw every allowed shot in the frame of the press and blend onto the server path unseen', () => {
    const report = runShotScenario({ oneWayMs: 75, jitterMs: 40, seed: 3 });
    console.info('predicted shots:', JSON.stringify(report));
    expect(report.presses).toBeGreaterThan(15);
    expect(report.shownAtOnce).toBe(report.presses);
    expect(report.serverShots).toBe(report.presses);
    expect(report.matched).toBe(report.serverShots);
    // One CSS pixel is about 2.7 world units on a 1920 px wide 16:9 window.
    expect(report.maxVisibleJump).toBeLessThan(2.7 * 3);
    expect(Math.abs(report.energyError)).toBeLessThan(2);
  });

  it('drop the shots the server refused within 2 × RTT', () => {
    const report = runShotScenario({ oneWayMs: 75, jitterMs: 40, seed: 4, drainFromMs: 4000 });
    console.info('refused shots:', JSON.stringify(report));
    expect(report.refused).toBeGreaterThan(0);
    expect(report.refusedShownMs).toBeLessThanOrEqual(2 * 150 + 16);
    // The client's energy follows the server's down, so it soon stops predicting shots at all.
    expect(report.refused).toBeLessThan(report.presses - report.serverShots + 1);
  });

  it('keep a held trigger (auto-fire) matched shot for shot: no fired shot dropped as refused', () => {
    for (const seed of [5, 6, 7]) {
      const report = runShotScenario({ oneWayMs: 75, jitterMs: 40, seed, hold: true });
      console.info('held trigger:', JSON.stringify(report));
      expect(report.serverShots).toBeGreaterThan(30);
      expect(report.matched).toBe(report.serverShots);
      expect(report.dropped).toBe(0);
      expect(report.maxVisibleJump).toBeLessThan(2.7 * 3);
    }
  });
});
