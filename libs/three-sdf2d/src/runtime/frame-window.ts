/**
 * Frame durations collected since the last autoscaler decision. Kept as a plain growable array
 * that is cleared in place, so steady-state frames do not allocate.
 */
export class FrameWindow {
  private readonly samples: number[] = [];
  /** Clock time at the end of each sample, parallel to `samples`. */
  private readonly ends: number[] = [];
  private readonly sorted: number[] = [];
  /** Clock time (ms) at which the window began, or NaN while empty. */
  start = Number.NaN;

  get count(): number {
    return this.samples.length;
  }

  add(frameMs: number, nowMs: number): void {
    if (this.samples.length === 0) this.start = nowMs - frameMs;
    this.samples.push(frameMs);
    this.ends.push(nowMs);
  }

  /** Milliseconds covered by the window at `nowMs`. */
  elapsed(nowMs: number): number {
    return this.samples.length === 0 ? 0 : nowMs - this.start;
  }

  clear(): void {
    this.samples.length = 0;
    this.ends.length = 0;
    this.start = Number.NaN;
  }

  /**
   * The `p`-quantile (nearest rank) of the frame durations that ended after `sinceMs` (all by
   * default), or NaN when there are none.
   */
  percentile(p: number, sinceMs = Number.NEGATIVE_INFINITY): number {
    this.sorted.length = 0;
    for (let i = 0; i < this.samples.length; i++) {
      if ((this.ends[i] ?? 0) > sinceMs) this.sorted.push(this.samples[i] ?? 0);
    }
    if (this.sorted.length === 0) return Number.NaN;
    this.sorted.sort((a, b) => a - b);
    // Isolated stalls (shader compilation, GC, a debugger) longer than 4× the median are dropped
    // when they are under a fifth of the window; p90 of a short window would otherwise be one stall.
    const median = this.sorted[Math.floor(this.sorted.length / 2)] ?? 0;
    let n = this.sorted.length;
    let stalls = 0;
    while (stalls < n && (this.sorted[n - 1 - stalls] ?? 0) > 4 * median) stalls++;
    if (stalls <= 0.2 * n) n -= stalls;
    const rank = Math.min(n - 1, Math.max(0, Math.ceil(p * n) - 1));
    return this.sorted[rank] ?? Number.NaN;
  }

  /** Number of frames that ended after `sinceMs`. */
  countSince(sinceMs: number): number {
    let n = 0;
    for (let i = this.ends.length - 1; i >= 0 && (this.ends[i] ?? 0) > sinceMs; i--) n++;
    return n;
  }

  /** End time of the frame `n` frames before the last one (so `n` frames ended after it). */
  endBefore(n: number): number {
    return this.ends[this.ends.length - 1 - n] ?? this.start;
  }

  /** Mean frames per second over the window, or NaN when empty. */
  meanFps(): number {
    let sum = 0;
    for (const s of this.samples) sum += s;
    return sum > 0 ? (1000 * this.samples.length) / sum : Number.NaN;
  }
}
