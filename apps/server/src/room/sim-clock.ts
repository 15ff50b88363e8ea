import type { SimEvent, Simulation } from '@decla-red/game-core';
import type { GameMetrics } from '../metrics/metrics.js';

/** Most wall time handed to the simulation at once; beyond it the backlog is dropped, not replayed. */
export const MAX_CATCH_UP_MS = 250;

/**
 * Feeds wall time to the simulation's fixed-step accumulator and measures each step. A tick that
 * arrives more than {@link MAX_CATCH_UP_MS} late drops the excess (no spiral of death) and counts
 * the dropped steps, which is how "the room fell behind" shows up in metrics and the benchmark.
 */
export class SimClock {
  /** Steps run, and those dropped because the room fell behind. */
  steps = 0;
  droppedSteps = 0;
  /**
   * Per-step wall times (ms) since the last {@link SimClock.drain}: a ring that keeps the newest
   * `capacity` (a room nobody drains holds a fixed 8 bytes × capacity, and a drain after a long
   * run reports its latest steps rather than its first ones).
   */
  private readonly samples: Float64Array;
  /** Next slot to write, and how many slots hold a sample. */
  private head = 0;
  private filled = 0;
  /** Longest gap between ticks seen since the last drain, ms. */
  maxGapMs = 0;
  /** Busy and wall time of the current one-second load window, ms. */
  private busyMs = 0;
  private wallMs = 0;
  /** Share of wall time spent simulating in the last full window, 0–100 (tick health). */
  loadPercent = 0;

  /** @param capacity - per-step samples kept between drains (16384 = 82 s at 200 Hz) */
  constructor(readonly capacity = 16_384) {
    this.samples = new Float64Array(Math.max(1, Math.floor(capacity)));
  }

  private record(ms: number): void {
    this.samples[this.head] = ms;
    this.head = (this.head + 1) % this.samples.length;
    if (this.filled < this.samples.length) this.filled++;
  }

  /** Runs the steps due after `deltaMs` and returns their events. */
  run(sim: Simulation, deltaMs: number, metrics?: GameMetrics): SimEvent[] {
    const safe = Number.isFinite(deltaMs) && deltaMs > 0 ? deltaMs : 0;
    if (safe > this.maxGapMs) this.maxGapMs = safe;
    let budget = safe;
    if (safe > MAX_CATCH_UP_MS) {
      const dropped = Math.floor(((safe - MAX_CATCH_UP_MS) / 1000) * sim.options.stepHz);
      this.droppedSteps += dropped;
      metrics?.stepsBehind.inc(dropped);
      budget = MAX_CATCH_UP_MS;
    }
    const before = sim.tick;
    const started = performance.now();
    const events = sim.advance(budget);
    const elapsed = performance.now() - started;
    const ran = sim.tick - before;
    this.busyMs += elapsed;
    this.wallMs += safe;
    if (this.wallMs >= 1000) {
      this.loadPercent = Math.min(100, Math.round((100 * this.busyMs) / this.wallMs));
      this.busyMs = 0;
      this.wallMs = 0;
    }
    if (ran > 0) {
      const perStep = elapsed / ran;
      this.steps += ran;
      for (let i = 0; i < ran; i++) {
        metrics?.stepSeconds.observe(perStep / 1000);
        this.record(perStep);
      }
    }
    return events;
  }

  /** Returns (oldest first) and clears the collected per-step times, and the longest gap. */
  drain(): { stepMs: number[]; maxGapMs: number } {
    const size = this.samples.length;
    const start = (this.head - this.filled + size) % size;
    const stepMs = Array.from({ length: this.filled }, (_, i) => this.samples[(start + i) % size] as number);
    const out = { stepMs, maxGapMs: this.maxGapMs };
    this.head = 0;
    this.filled = 0;
    this.maxGapMs = 0;
    return out;
  }
}
