// How far a light is from the view, and how much of it is left near the cut-off distance.

/** Distance from a point to an axis-aligned rectangle (0 inside). */
export function distanceToRect(x: number, y: number, x0: number, y0: number, x1: number, y1: number): number {
  const dx = Math.max(x0 - x, 0, x - x1);
  const dy = Math.max(y0 - y, 0, y - y1);
  return Math.hypot(dx, dy);
}

/** Light fade near the cut-off: 1 up to half the cut-off distance from the view, 0 at it. */
export function lightFade(distanceToView: number, cutoff: number): number {
  if (cutoff <= 0) return distanceToView <= 0 ? 1 : 0;
  const t = Math.min(1, Math.max(0, (distanceToView - 0.5 * cutoff) / (0.5 * cutoff)));
  return 1 - t * t * (3 - 2 * t);
}
