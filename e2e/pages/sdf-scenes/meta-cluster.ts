// A dense cluster of small MetaCircles, shared by the page (draws it) and the test (computes the
// exact smooth-union field on the CPU). 96 of them: more than one draw of the default variants holds.

/** [x, y, radius] of every circle, seeded. */
export function metaClusterCircles(): [number, number, number][] {
  let s = 4242;
  const rnd = () => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647;
  };
  return Array.from({ length: 96 }, () => [70 + rnd() * 180, 45 + rnd() * 110, 2 + rnd() * 4]);
}

/** The smooth union three-sdf2d's MetaCircle uses: −k·log2 Σ 2^(−dᵢ/k). */
export function metaClusterField(x: number, y: number, smoothing: number): number {
  let sum = 0;
  for (const [cx, cy, r] of metaClusterCircles()) sum += 2 ** (-(Math.hypot(x - cx, y - cy) - r) / smoothing);
  return -smoothing * Math.log2(sum);
}
