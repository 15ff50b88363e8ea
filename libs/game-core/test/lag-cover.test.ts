// Seeded scenario runs of a few seconds each: generous timeouts, so a loaded machine only slows them.
import { describe, expect, it } from 'vitest';
import { coverFigures, crossingRun } from './lag-scenarios.js';

describe('cover: dodging over the horizon of a planet', () => {
  it('at 150 ms RTT ± 40 ms: no hit on a target in cover on the server longer than the bound', () => {
    const f = coverFigures({ oneWayMs: 75 });
    expect(f.longHidden).toBeGreaterThan(100);
    expect(f.longHiddenHits).toBe(0);
    expect(f.open.shown).toBeGreaterThan(50);
    expect(f.open.rate).toBeGreaterThan(0.85);
  }, 60_000);

  it('at 400 ms RTT (beyond the bound) as well', () => {
    const f = coverFigures({ oneWayMs: 200 });
    expect(f.longHidden).toBeGreaterThan(100);
    expect(f.longHiddenHits).toBe(0);
  }, 60_000);
});

describe('cover while the target crosses behind a planet in open space', () => {
  it('at 150 ms RTT ± 40 ms: shown hits in the open confirmed, none on a target in cover past the bound', () => {
    const f = coverFigures({ oneWayMs: 75 }, crossingRun);
    expect(f.longHidden).toBeGreaterThan(100);
    expect(f.longHiddenHits).toBe(0);
    expect(f.open.shown).toBeGreaterThan(80);
    expect(f.open.rate).toBeGreaterThan(0.9);
  }, 60_000);

  /**
   * A view 800 ms older than the game draws (a stalled or lying client): its screen shows hits on
   * a target that has been in cover on the server for longer than the bound. The bound refuses
   * every one of them; the control run without it (rewind up to 5 s) lets the same shots hit, so
   * this test fails if rewind were unbounded.
   */
  it('a view older than the bound: 0 hits on targets in cover past it; an unbounded rewind would hit them', () => {
    const bounded = coverFigures({ oneWayMs: 75, viewDelayMs: 800 }, crossingRun);
    const unbounded = coverFigures({ oneWayMs: 75, viewDelayMs: 800, maxRewindMs: 5000 }, crossingRun);
    expect(bounded.longHiddenShown).toBeGreaterThanOrEqual(30);
    expect(bounded.longHiddenHits).toBe(0);
    expect(unbounded.longHiddenShown).toBe(bounded.longHiddenShown);
    expect(unbounded.longHiddenHits).toBeGreaterThanOrEqual(0.8 * bounded.longHiddenShown);
  }, 60_000);
});
