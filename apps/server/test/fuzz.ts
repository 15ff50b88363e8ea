import { Rng } from '@decla-red/game-core';

/** Seeded junk for the robustness tests, so a failure replays. */

/** Deterministic pseudo-random numbers (game-core's seeded mulberry32) so a failure can be replayed. */
export function rng(seed: number): () => number {
  const prng = new Rng(seed);
  return () => prng.next();
}

/** A random message payload: numbers out of range, NaN, long strings, nested junk, bytes. */
export function randomValue(next: () => number, depth = 0): unknown {
  const pick = Math.floor(next() * 10);
  switch (pick) {
    case 0:
      return next() * 2e9 - 1e9;
    case 1:
      return [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, -0][Math.floor(next() * 4)];
    case 2:
      return 'x'.repeat(Math.floor(next() * 300));
    case 3:
      return next() < 0.5;
    case 4:
      return null;
    case 5:
      return depth > 2
        ? 1
        : Array.from({ length: Math.floor(next() * 5) }, () => randomValue(next, depth + 1));
    case 6:
      return depth > 2
        ? {}
        : Object.fromEntries(
            ['seq', 'moveX', 'aimY', 'shoot', 'width', 'fps', '__proto__', 'constructor'].map((k) => [
              k,
              randomValue(next, depth + 1),
            ]),
          );
    case 7:
      return { seq: 1, moveX: next() * 4 - 2, moveY: 0, aimX: 1, aimY: 0, shoot: 'yes' };
    case 8:
      return new Uint8Array(Math.floor(next() * 64)).map(() => Math.floor(next() * 256));
    default:
      return undefined;
  }
}
