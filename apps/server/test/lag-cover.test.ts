import { MAX_REWIND_MS } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { crossing } from './cover-run.js';

/*
 * Cover through the room, deterministically: GameRoom's pipeline on a simulated clock
 * (room-pipeline.ts), 150 ms RTT ± 40 ms of simulated network. In open space a target flies left
 * and right behind a planet of radius ~120 that stands between it and the shooter; the shooter's
 * client draws the target from its decoded patches (100 ms interpolation, plus `viewDelayMs` for a
 * stale or lying client), aims at it with lead and flies its own copy of each shot through the same
 * world to decide whether its screen shows a hit.
 */

function figures(viewDelayMs: number, maxRewindMs?: number) {
  const all = Array.from({ length: 16 }, (_, i) => i + 1).flatMap((seed) =>
    crossing(seed, viewDelayMs, maxRewindMs),
  );
  const long = all.filter((o) => o.hiddenMs > MAX_REWIND_MS);
  const open = all.filter((o) => o.hiddenMs === 0 && o.shown);
  const f = {
    shots: all.length,
    longHidden: long.length,
    longHiddenShown: long.filter((o) => o.shown).length,
    longHiddenHits: long.filter((o) => o.hit).length,
    openShown: open.length,
    openConfirmed: open.filter((o) => o.hit).length,
  };
  console.info(
    `room cover, view +${viewDelayMs} ms, bound ${maxRewindMs ?? MAX_REWIND_MS} ms: ${JSON.stringify(f)}`,
  );
  return f;
}

describe('cover through the room (simulated clock, 150 ms RTT ± 40 ms)', () => {
  it('confirms shown hits in the open and none on a target in cover on the server past the bound', () => {
    const f = figures(0);
    expect(f.longHidden).toBeGreaterThan(50);
    expect(f.longHiddenHits).toBe(0);
    expect(f.openShown).toBeGreaterThan(30);
    expect(f.openConfirmed / f.openShown).toBeGreaterThan(0.85);
  }, 180_000);

  it('refuses a view older than the bound every hit on a target in cover past it; unbounded, they land', () => {
    const bounded = figures(800);
    const unbounded = figures(800, 5000);
    expect(bounded.longHiddenShown).toBeGreaterThanOrEqual(15);
    expect(bounded.longHiddenHits).toBe(0);
    expect(unbounded.longHiddenHits).toBeGreaterThanOrEqual(0.8 * unbounded.longHiddenShown);
    expect(unbounded.longHiddenShown).toBeGreaterThanOrEqual(15);
  }, 180_000);
});
