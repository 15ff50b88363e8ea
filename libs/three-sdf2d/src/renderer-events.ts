import type { Shape } from './drawables/shape.js';
import type { Light } from './lights/descriptor.js';
import type { SdfFrameStats } from './settings.js';

/** Anything `add()` accepts. */
export type Drawable = Shape | Light;

/** Events of {@link SdfRenderer}. */
export interface SdfRendererEventMap {
  /** Every queued shader variant finished compiling. */
  compiled: object;
  /** Just before a frame's GL work starts (GPU timers hook here). */
  beforerender: object;
  /** The distance pass was submitted and the lighting pass is next (per-pass GPU timers). */
  afterdistance: object;
  /** GI mode: around each cascade's draw, top cascade (`count − 1`) first (per-cascade timers). */
  gicascade: { cascade: number; count: number; phase: 'begin' | 'end' };
  /** A frame was submitted; `stats` is the renderer's live stats object. */
  render: { stats: SdfFrameStats };
}
