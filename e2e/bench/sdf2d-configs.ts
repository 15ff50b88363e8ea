// Benchmark (c): sdf-2d in its fastest configuration that still draws every object. sdf-2d drops
// the circles beyond its largest shader step in a tile without a word, so the fastest tiling is
// only fair when its coverage matches a configuration that cannot drop anything.

/** sdf-2d's tiling: tiles per side, and the per-tile circle counts it compiles shaders for. */
export interface Sdf2dConfig {
  tileMultiplier: number;
  circleSteps: number[];
}

/** What one configuration measured on the thesis scene. */
export interface Sdf2dConfigResult {
  label: string;
  config: Sdf2dConfig;
  /** Median ms of sdf-2d and of three-sdf2d in the same interleaved rounds (null: not timed). */
  ms: number | null;
  tiledMs: number | null;
  /** sdf-2d ÷ three-sdf2d: robust to the machine's load, which hits both alike. */
  ratio: number | null;
  coverage: number;
  extra: number;
  /** Coverage equals the reference's (nothing dropped). */
  complete: boolean;
}

/** sdf-2d's steps 0, 1, 2, 4, … up to `cap` (a power of two). */
export function stepsUpTo(cap: number): number[] {
  const steps = [0];
  for (let s = 1; s <= cap; s *= 2) steps.push(s);
  return steps;
}

export const configLabel = (c: Sdf2dConfig) =>
  `${c.tileMultiplier}×${c.tileMultiplier} tiles, steps ≤ ${c.circleSteps.at(-1)}`;

/** Every tile count × step cap. */
export function configGrid(tiles: readonly number[], caps: readonly number[]): Sdf2dConfig[] {
  return tiles.flatMap((t) => caps.map((cap) => ({ tileMultiplier: t, circleSteps: stepsUpTo(cap) })));
}

/**
 * Measures every configuration and picks the fastest complete one. A configuration is complete when
 * its coverage is the reference's (a configuration checked to drop nothing) within `tolerance`
 * (share of the object area); only complete ones are timed, each interleaved with three-sdf2d so
 * the ranking (by ratio) does not depend on what else the machine is doing.
 */
export async function fastestComplete(
  grid: readonly Sdf2dConfig[],
  reference: Sdf2dConfig,
  measure: (c: Sdf2dConfig) => Promise<{ ms: number; tiledMs: number }>,
  coverageOf: (c: Sdf2dConfig) => Promise<{ coverage: number; extra: number }>,
  tolerance: number,
): Promise<{ results: Sdf2dConfigResult[]; chosen: Sdf2dConfigResult; referenceCoverage: number }> {
  const ref = await coverageOf(reference);
  const results: Sdf2dConfigResult[] = [];
  for (const config of grid) {
    const c = await coverageOf(config);
    const complete = c.coverage >= ref.coverage - tolerance;
    const t = complete ? await measure(config) : null;
    const ratio = t ? t.ms / t.tiledMs : null;
    results.push({
      label: configLabel(config),
      config,
      ms: t?.ms ?? null,
      tiledMs: t?.tiledMs ?? null,
      ratio,
      ...c,
      complete,
    });
  }
  const complete = results.filter((r) => r.complete).sort((a, b) => a.ratio! - b.ratio!);
  const chosen = complete[0];
  if (!chosen) throw new Error('no sdf-2d configuration drew every object; add larger step caps');
  return { results, chosen, referenceCoverage: ref.coverage };
}
