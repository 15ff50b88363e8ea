/** Resolution scales of the two passes, each relative to the canvas (1 = full resolution). */
export interface QualityScales {
  readonly distanceScale: number;
  readonly lightsScale: number;
  /** GI's cascade-0 probe spacing in pixels (the cascade resolution), on ladders built with `giProbeSpacing`. */
  readonly giProbeSpacing?: number;
}

/**
 * Quality levels sorted from cheapest to most expensive. The autoscaler moves along this list,
 * which keeps its search one-dimensional and lets it bisect and remember failed levels.
 */
export type QualityLadder = readonly QualityScales[];

/** Options of {@link createQualityLadder}; defaults follow sdf-2d's autoscaler. */
export interface QualityLadderOptions {
  /** @defaultValue 0.33 (sdf-2d's starting distance scale) */
  startDistance?: number;
  /** @defaultValue 1 */
  startLights?: number;
  /** Factor per step down of the distance scale. @defaultValue 1.25 */
  distanceRatio?: number;
  /** Factor per step down of the lights scale. @defaultValue 1.5 */
  lightsRatio?: number;
  /** @defaultValue 0.1 */
  minDistance?: number;
  /** @defaultValue 1 */
  maxDistance?: number;
  /** @defaultValue 0.2 */
  minLights?: number;
  /** @defaultValue 1 */
  maxLights?: number;
  /**
   * Also scale GI's cascade resolution: each step down multiplies the probe spacing by `ratio`
   * (coarser cascades), each step up divides it, within `min`–`max` pixels. Omit for direct-light
   * scenes (levels then carry no `giProbeSpacing`).
   */
  giProbeSpacing?: {
    readonly start: number;
    readonly ratio?: number;
    readonly min?: number;
    readonly max?: number;
  };
}

const clamp = (v: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, v));
const round = (v: number): number => Math.round(v * 1000) / 1000;

/**
 * Builds the default ladder: from the start scales, each step down divides the distance scale by
 * `distanceRatio` and the lights scale by `lightsRatio` (sdf-2d's ÷1.25 / ÷1.5), each step up
 * multiplies them, clamped to sdf-2d's ranges. Levels that clamp to the same pair are merged.
 *
 * @returns the ladder and the index of the start level
 */
export function createQualityLadder(options: QualityLadderOptions = {}): {
  ladder: QualityLadder;
  startLevel: number;
} {
  const o = {
    startDistance: 0.33,
    startLights: 1,
    distanceRatio: 1.25,
    lightsRatio: 1.5,
    minDistance: 0.1,
    maxDistance: 1,
    minLights: 0.2,
    maxLights: 1,
    ...options,
  };
  const gi = options.giProbeSpacing;
  const giAt = (n: number) =>
    gi ? round(clamp(gi.start / (gi.ratio ?? 1.25) ** n, gi.min ?? 1, gi.max ?? 8)) : undefined;
  const at = (n: number): QualityScales => {
    const spacing = giAt(n);
    return {
      distanceScale: round(clamp(o.startDistance * o.distanceRatio ** n, o.minDistance, o.maxDistance)),
      lightsScale: round(clamp(o.startLights * o.lightsRatio ** n, o.minLights, o.maxLights)),
      ...(spacing === undefined ? {} : { giProbeSpacing: spacing }),
    };
  };
  const same = (a: QualityScales, b: QualityScales): boolean =>
    a.distanceScale === b.distanceScale &&
    a.lightsScale === b.lightsScale &&
    a.giProbeSpacing === b.giProbeSpacing;

  const down: QualityScales[] = [];
  for (let n = -1; n > -64; n--) {
    const s = at(n);
    if (same(s, down[down.length - 1] ?? at(0))) break;
    down.push(s);
  }
  const up: QualityScales[] = [];
  for (let n = 1; n < 64; n++) {
    const s = at(n);
    if (same(s, up[up.length - 1] ?? at(0))) break;
    up.push(s);
  }
  return { ladder: [...down.reverse(), at(0), ...up], startLevel: down.length };
}

/**
 * Relative per-frame cost of a level, used only to size the first step down: both passes cost
 * about their pixel count. Fixed overheads make real ratios smaller, so jumps stay conservative.
 */
export function relativeCost(s: QualityScales): number {
  const passes = 0.5 * s.distanceScale ** 2 + 0.5 * s.lightsScale ** 2;
  // The cascades cost about their probe count: (4 px / spacing)² of the default's.
  return s.giProbeSpacing === undefined ? passes : passes + (4 / s.giProbeSpacing) ** 2;
}
