/**
 * The package tests' one seeded PRNG: deterministic numbers in [0, 1) from a 32-bit LCG
 * (Numerical Recipes' constants), so every randomised test replays the same inputs.
 */
export function seededRandom(seed: number): () => number {
  let x = seed >>> 0;
  return () => {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    return x / 2 ** 32;
  };
}
