/**
 * Where off-screen arrows may go: the screen inset by a margin, shrunk so that it stays clear of
 * the HUD's fixed controls (score bar, ⚙, "Scores", minimap, ping corner). Each control pushes the
 * screen edge it sits on inward past itself; arrows then run along the frame's border.
 */

/** A rectangle in CSS px, relative to the play field. */
export interface Rect {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

/** The HUD's fixed controls arrows must not cover (selectors, looked up in the document). */
export const HUD_OBSTACLES = [
  '.score-bar',
  '.settings-button',
  '.scoreboard-button',
  '.minimap',
  '.net-status',
];

/** Half an arrow's largest extent (16 × 18 px, rotated) plus a gap, px. */
const ARROW_CLEARANCE = 14;
/** How often the controls are measured again, ms (they move only on resize and layout changes). */
const MEASURE_MS = 500;

/**
 * The safe frame of a `width` × `height` field with `obstacles` (field coordinates): the field
 * inset by `margin`, each obstacle moving the edge nearest to it (top or bottom on a tie) past
 * itself plus {@link ARROW_CLEARANCE}. An obstacle in the middle of the field is ignored. The
 * frame never shrinks below a quarter of the field's width and height around its centre.
 */
export function safeFrame(width: number, height: number, obstacles: readonly Rect[], margin: number): Rect {
  const frame = { left: margin, top: margin, right: width - margin, bottom: height - margin };
  for (const o of obstacles) {
    if (o.right <= o.left || o.bottom <= o.top) continue;
    const gaps = { top: o.top, bottom: height - o.bottom, left: o.left, right: width - o.right };
    const nearest = Math.min(gaps.top, gaps.bottom, gaps.left, gaps.right);
    if (nearest > Math.min(width, height) / 3) continue;
    if (gaps.top === nearest) frame.top = Math.max(frame.top, o.bottom + ARROW_CLEARANCE);
    else if (gaps.bottom === nearest) frame.bottom = Math.min(frame.bottom, o.top - ARROW_CLEARANCE);
    else if (gaps.left === nearest) frame.left = Math.max(frame.left, o.right + ARROW_CLEARANCE);
    else frame.right = Math.min(frame.right, o.left - ARROW_CLEARANCE);
  }
  frame.top = Math.min(frame.top, height * 0.375);
  frame.bottom = Math.max(frame.bottom, height * 0.625);
  frame.left = Math.min(frame.left, width * 0.375);
  frame.right = Math.max(frame.right, width * 0.625);
  return frame;
}

/**
 * Where a ray from the field's centre at `angle` (radians, y up) leaves `frame` (which holds the
 * centre): the arrow's position toward a character in that direction.
 */
export function framePoint(
  angle: number,
  width: number,
  height: number,
  frame: Rect,
): { x: number; y: number } {
  const cx = width / 2;
  const cy = height / 2;
  const dx = Math.cos(angle);
  const dy = -Math.sin(angle);
  const tx =
    dx > 1e-9 ? (frame.right - cx) / dx : dx < -1e-9 ? (frame.left - cx) / dx : Number.POSITIVE_INFINITY;
  const ty =
    dy > 1e-9 ? (frame.bottom - cy) / dy : dy < -1e-9 ? (frame.top - cy) / dy : Number.POSITIVE_INFINITY;
  const t = Math.max(0, Math.min(tx, ty));
  return { x: cx + dx * t, y: cy + dy * t };
}

/** Measures the HUD controls around a field element, at most every {@link MEASURE_MS}. */
export class SafeFrameMeter {
  private measuredAt = Number.NEGATIVE_INFINITY;
  private key = '';
  private frame: Rect = { left: 0, top: 0, right: 0, bottom: 0 };

  constructor(
    private readonly field: HTMLElement,
    private readonly margin: number,
    private readonly selectors: readonly string[] = HUD_OBSTACLES,
  ) {}

  /** The safe frame for a `width` × `height` field at `now` (ms). */
  get(now: number, width: number, height: number): Rect {
    const key = `${width}x${height}`;
    if (key === this.key && now - this.measuredAt < MEASURE_MS) return this.frame;
    this.key = key;
    this.measuredAt = now;
    const origin = this.field.getBoundingClientRect();
    const obstacles: Rect[] = [];
    const doc = this.field.ownerDocument;
    for (const selector of this.selectors) {
      for (const el of Array.from(doc.querySelectorAll(selector))) {
        const r = el.getBoundingClientRect();
        obstacles.push({
          left: r.left - origin.left,
          top: r.top - origin.top,
          right: r.right - origin.left,
          bottom: r.bottom - origin.top,
        });
      }
    }
    this.frame = safeFrame(width, height, obstacles, this.margin);
    return this.frame;
  }
}
