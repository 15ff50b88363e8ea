import type { SimEvent, Simulation } from '@decla-red/game-core';
import type { GameMetrics } from '../http/metrics.js';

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
  /** Per-step wall times (ms) since the last {@link SimClock.drain}; bounded ring. */
  private samples: number[] = [];
  /** Longest gap between ticks seen since the last drain, ms. */
  maxGapMs = 0;
  /** Busy and wall time of the current one-second load window, ms. */
  private busyMs = 0;
  private wallMs = 0;
  /** Share of wall time spent simulating in the last full window, 0–100 (tick health). */
  loadPercent = 0;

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
        if (this.samples.length < 100_000) this.samples.push(perStep);
      }
    }
    return events;
  }

  /** Returns and clears the collected per-step times and the longest gap. */
  drain(): { stepMs: number[]; maxGapMs: number } {
    const out = { stepMs: this.samples, maxGapMs: this.maxGapMs };
    this.samples = [];
    this.maxGapMs = 0;
    return out;
  }
}
