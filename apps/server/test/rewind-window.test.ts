import { MAX_REWIND_MS, Rng } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { crossing, type Link, type Outcome } from './cover-run.js';

describe('rewind bound by the latency the server measures (simulated clock)', () => {
  const runs = (link: Link) =>
    Array.from({ length: 8 }, (_, i) => i + 1).flatMap((seed) => crossing(seed, 0, MAX_REWIND_MS, link));

  it('a 0 ms client claiming 250 ms on every shot, or alternating per shot, gets its real view age plus the margin', () => {
    // Real one-way delay 0–2 ms; the server's pings measure that. The client claims +150 ms on top
    // of its 100 ms interpolation (the full 250 ms), on every shot or on every other one.
    const pings = new Rng(7);
    const measured = () => 1 + pings.next() * 2;
    const always = runs({ base: 1, jitter: 1, claim: () => 150, measured });
    const alternate = runs({ base: 1, jitter: 1, claim: (n) => (n % 2 ? 150 : 0), measured });
    const unmeasured = runs({ base: 1, jitter: 1, claim: () => 150 });
    const best = (o: Outcome[]) => Math.max(...o.map((x) => x.rewindMs));
    // Expected view age ≈ 2 ms RTT + 100 ms + 12.5 ms; margin 50 ms + 4 × jitter: well under 250.
    const ceiling = 3 + 100 + 12.5 + 50 + 4 * 2 + 5;
    const coverHits = (o: Outcome[]) => o.filter((x) => x.hiddenMs > ceiling && x.hit).length;
    const coverShots = (o: Outcome[]) => o.filter((x) => x.hiddenMs > ceiling).length;
    console.info(
      `rewind window: 0 ms client claiming 250 ms — best rewind ${best(always)} ms (alternating: ${best(alternate)} ms, ` +
        `unmeasured: ${best(unmeasured)} ms); hits on targets in cover > ${ceiling} ms: ` +
        `${coverHits(always)}/${coverShots(always)} shots (alternating ${coverHits(alternate)}/${coverShots(alternate)}, ` +
        `unmeasured ${coverHits(unmeasured)}/${coverShots(unmeasured)})`,
    );
    expect(best(always)).toBeLessThanOrEqual(ceiling);
    expect(best(alternate)).toBeLessThanOrEqual(ceiling);
    expect(coverHits(always)).toBe(0);
    expect(coverHits(alternate)).toBe(0);
    // Without the measurement the same lie reaches the full bound and hits targets in cover.
    expect(best(unmeasured)).toBeGreaterThan(240);
    expect(coverShots(always)).toBeGreaterThanOrEqual(10);
    expect(coverShots(alternate)).toBeGreaterThanOrEqual(10);
  }, 180_000);

  it('at 150 ms RTT ± 40 ms an honest client measured by the server keeps its hits in the open', () => {
    // The pings cross the same network: two one-way delays of 75 ± 40 ms.
    const pings = new Rng(99);
    const measured = () => 150 + (pings.next() * 2 - 1) * 40 + (pings.next() * 2 - 1) * 40;
    const agreement = (measure?: () => number) => {
      const link: Link = { base: 75, jitter: 40, claim: () => 0, ...(measure ? { measured: measure } : {}) };
      const all = Array.from({ length: 16 }, (_, i) => i + 1).flatMap((seed) =>
        crossing(seed, 0, MAX_REWIND_MS, link),
      );
      const open = all.filter((o) => o.hiddenMs === 0 && o.shown);
      return { shown: open.length, confirmed: open.filter((o) => o.hit).length };
    };
    const windowed = agreement(measured);
    const claimOnly = agreement();
    console.info(
      `rewind window, honest 150 ± 40 ms: ${windowed.confirmed}/${windowed.shown} shown hits in the open confirmed ` +
        `(claim only bounded, same runs: ${claimOnly.confirmed}/${claimOnly.shown})`,
    );
    expect(windowed.shown).toBeGreaterThan(30);
    expect(windowed.confirmed / windowed.shown).toBeGreaterThan(0.85);
    // Honest players lose nothing to the window.
    expect(windowed.confirmed).toBeGreaterThanOrEqual(claimOnly.confirmed);
  }, 180_000);
});
