import { describe, expect, test } from 'vitest';
import { modelBandwidth } from '../bench/bandwidth.js';
import { CURRENT_PROFILE } from '../bench/bandwidth-profiles.js';

// The bench's deterministic bandwidth model (simulated clock, Colyseus' real encoder): bytes, not
// time, so the figures are the same on any machine. One seed each keeps it to a few seconds; the
// bench pools three and prints them (`pnpm run bench -- --scale`).
const ROUND_START = { warmupSeconds: 1, seconds: 4, seeds: [1] } as const;

describe('bandwidth model: the round start stays under the per-client goal', () => {
  // Before round-start spawns were spread (each team one crowd) these were 18.4 KB/s and 20.3 KB/s.
  test('64 players: p95 per client < 12 000 B/s in game seconds 1–5', () => {
    const result = modelBandwidth(CURRENT_PROFILE, 64, 32, ROUND_START);
    console.log(
      `round start, 64 players: p95 ${Math.round(result.p95)} B/s, mean ${Math.round(result.mean)}`,
    );
    expect(result.clients).toBe(32);
    expect(result.mean).toBeGreaterThan(1000); // it measured something
    expect(result.p95).toBeLessThan(12_000);
  });

  test('256 players: p95 per client < 20 000 B/s in game seconds 1–5', () => {
    const result = modelBandwidth(CURRENT_PROFILE, 256, 32, ROUND_START);
    console.log(
      `round start, 256 players: p95 ${Math.round(result.p95)} B/s, mean ${Math.round(result.mean)}`,
    );
    expect(result.mean).toBeGreaterThan(1000);
    expect(result.p95).toBeLessThan(20_000);
  });
});
