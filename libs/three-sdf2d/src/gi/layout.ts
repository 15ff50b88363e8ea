/**
 * Geometry of the radiance cascades for one frame.
 *
 * Cascade i has probes every `spacing0 · 2^i` world units and casts `4^(i+1)` rays per probe over
 * the distance interval [start(i), start(i+1)), with start(i) = interval0 · (4^i − 1) / 3: each
 * cascade sees 4× farther with 4× the directions and ¼ of the probes, so every cascade costs the
 * same. Rays are pre-averaged in fours before they are stored (a probe of cascade i keeps 4^i
 * values), so every cascade fits one texture of the size of cascade 0's probe grid. The layout is
 * direction-first: the texture is cut into 2^i × 2^i blocks, one per direction group, each holding
 * that direction for every probe, so neighbouring probes of one direction are neighbouring texels
 * and the merge interpolates between them with a single bilinear fetch.
 */
export interface CascadeLayout {
  /** Number of cascades (the last one's interval reaches the view diagonal). */
  readonly count: number;
  /** Probes of cascade 0 per axis; multiples of 2^(count − 1), so every block is whole. */
  readonly probesX: number;
  readonly probesY: number;
  /** World distance between cascade-0 probes. */
  readonly spacing0: number;
  /**
   * Length of cascade 0's interval: the spacing, or up to `MAX_INTERVAL_STRETCH` (2) spacings
   * when that lets one cascade fewer reach the diagonal.
   */
  readonly interval0: number;
}

/** Start of cascade `i`'s ray interval (world units). */
export function intervalStart(layout: CascadeLayout, i: number): number {
  return (layout.interval0 * (4 ** i - 1)) / 3;
}

/** Cascades needed so that the last interval ends beyond `diagonal`. */
export function cascadeCount(diagonal: number, interval0: number): number {
  if (!(diagonal > 0) || !(interval0 > 0)) return 1;
  // interval0 · (4^n − 1) / 3 ≥ diagonal
  return Math.max(1, Math.ceil(Math.log(1 + (3 * diagonal) / interval0) / Math.log(4) - 1e-9));
}

/** Longest cascade-0 interval, in probe spacings, before another cascade is added instead. */
export const MAX_INTERVAL_STRETCH = 2;

/** Largest cascade-0 probe grid per axis: bounds the targets whatever the spacing asked for. */
export const MAX_PROBES = 2048;

/**
 * The layout for a view `viewWidth × viewHeight` (world units) drawn `outputWidth` pixels wide,
 * with cascade-0 probes every `probeSpacing` output pixels.
 */
export function cascadeLayout(
  viewWidth: number,
  viewHeight: number,
  outputWidth: number,
  probeSpacing: number,
): CascadeLayout {
  if (!(viewWidth > 0) || !(viewHeight > 0) || !(outputWidth > 0))
    throw new Error('three-sdf2d: the GI cascade layout needs a non-empty view');
  const pixels = Math.max(0.5, Number.isFinite(probeSpacing) ? probeSpacing : 6);
  let spacing0 = (pixels * viewWidth) / outputWidth;
  // Never more probes than MAX_PROBES on the long axis.
  spacing0 = Math.max(spacing0, Math.max(viewWidth, viewHeight) / MAX_PROBES);
  const diagonal = Math.hypot(viewWidth, viewHeight);
  let count = cascadeCount(diagonal, spacing0);
  let interval0 = spacing0;
  // One cascade fewer when cascade 0's interval may stretch to reach the diagonal: a longer
  // first interval than the probe spacing keeps the penumbrae right and saves a whole cascade.
  const stretched = (3 * diagonal) / (4 ** (count - 1) - 1);
  if (count > 1 && stretched <= MAX_INTERVAL_STRETCH * spacing0) {
    count--;
    interval0 = stretched;
  }
  const block = 2 ** (count - 1);
  const probesX = Math.ceil(viewWidth / spacing0 / block) * block;
  const probesY = Math.ceil(viewHeight / spacing0 / block) * block;
  return { count, probesX, probesY, spacing0, interval0 };
}
