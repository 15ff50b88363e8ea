/** What a frame-time consumer needs; three-sdf2d's QualityAutoscaler has this shape. */
export interface FrameSink {
  addFrame(frameMs: number, nowMs: number): void;
  discardWindow(nowMs: number): void;
}

/** Gaps longer than this (ms) are a hidden tab or a paused loop, not a slow frame. */
const STALL_MS = 250;
/** Weight of the newest frame in the smoothed frame time. */
const SMOOTHING = 0.1;

/**
 * Measures the time between rendered frames for the insights and the autoscaler. Only frames of a
 * continuous loop count: with `frameloop="demand"` the gaps are idle time, so the sink's window is
 * dropped instead of being fed a fake low frame rate.
 */
export class FrameClock {
  /** Smoothed frame time in ms (0 before two continuous frames). */
  frameMs = 0;
  private last = Number.NaN;

  constructor(public sink: FrameSink | null = null) {}

  /** Smoothed frames per second (0 before two continuous frames). */
  get fps(): number {
    return this.frameMs > 0 ? 1000 / this.frameMs : 0;
  }

  /** Call once per rendered frame; `continuous` is false when frames are only drawn on demand. */
  tick(nowMs: number, continuous: boolean): void {
    const gap = nowMs - this.last;
    this.last = nowMs;
    if (!continuous || !(gap >= 0) || gap > STALL_MS) {
      this.sink?.discardWindow(nowMs);
      return;
    }
    this.frameMs = this.frameMs === 0 ? gap : this.frameMs + SMOOTHING * (gap - this.frameMs);
    this.sink?.addFrame(gap, nowMs);
  }
}
