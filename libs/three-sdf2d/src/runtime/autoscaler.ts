import { EventDispatcher } from 'three';
import type { FrameTimeListener } from './animation.js';
import type {
  QualityAutoscalerEventMap,
  QualityAutoscalerOptions,
  QualityChangeReason,
} from './autoscaler-options.js';
import { FrameWindow } from './frame-window.js';
import {
  createQualityLadder,
  type QualityLadder,
  type QualityScales,
  relativeCost,
} from './quality-ladder.js';

export type {
  QualityAutoscalerEventMap,
  QualityAutoscalerOptions,
  QualityChangeReason,
} from './autoscaler-options.js';

interface FailedLevel {
  level: number;
  /**
   * Frame time divided by the level's modelled cost when it failed. The model ignores fixed
   * overheads, so this index reads higher at cheaper levels: comparing it across levels can miss
   * a load drop but not invent one.
   */
  loadIndex: number;
  /** Clock (ms) when the failure was recorded. */
  at: number;
}

/** A retried failed level waits this long at first (ms); each repeated failure doubles it. */
const FIRST_RETRY_MS = 5000;
const MAX_RETRY_MS = 160_000;
/** Fall of the load index that counts as a load drop (well above browser frame-time noise). */
const LOAD_DROP_RATIO = 1.5;

/**
 * Trades the distance and lights render scales for frame rate.
 *
 * Starts from sdf-2d's policy (target 30 ± 5 fps from the 90th-percentile frame time, windows from
 * 500 ms doubling to 10 s) but searches a ladder of levels: it remembers the lowest level that was
 * too slow and never retries it until the measured frame rate shows the load dropped enough, which
 * stops the up/down oscillation; it bisects toward that ceiling, resets to short windows after
 * every change and reacts at once to large deviations, so recovery takes seconds, not minutes.
 *
 * @example
 * ```ts
 * const autoscaler = new QualityAutoscaler({
 *   apply: (scales) => sdf.setSettings(scales),
 * });
 * autoscaler.addEventListener('change', (e) => console.log(e.reason, e.scales));
 * runAnimation(draw, { frameListener: autoscaler });
 * ```
 */
export class QualityAutoscaler
  extends EventDispatcher<QualityAutoscalerEventMap>
  implements FrameTimeListener
{
  private levels: QualityLadder;
  readonly targetFps: number;
  readonly tolerance: number;
  private readonly percentileQ: number;
  private readonly minInterval: number;
  private readonly maxInterval: number;
  private readonly minSamples: number;
  private readonly settleFrames: number;
  private readonly apply: ((scales: QualityScales) => void) | undefined;
  private readonly refreshRate: number;
  private readonly retryAfter = new Map<number, number>();
  private readonly window = new FrameWindow();
  private currentLevel: number;
  private interval: number;
  private settle = 0;
  private lastFastCheck = Number.NEGATIVE_INFINITY;
  private failed: FailedLevel | null = null;
  private knownGood = -1;
  private isEnabled: boolean;
  private last: QualityAutoscalerEventMap['measure'] | null = null;

  constructor(options: QualityAutoscalerOptions = {}) {
    super();
    const defaults = createQualityLadder();
    this.levels = options.ladder ?? defaults.ladder;
    if (this.levels.length === 0) throw new Error('three-sdf2d: QualityAutoscaler needs a non-empty ladder.');
    this.targetFps = options.targetFps ?? 30;
    this.tolerance = options.tolerance ?? 5;
    this.percentileQ = options.percentile ?? 0.9;
    this.minInterval = options.minInterval ?? 500;
    this.maxInterval = options.maxInterval ?? 10_000;
    this.minSamples = options.minSamples ?? 5;
    this.settleFrames = options.settleFrames ?? 2;
    this.apply = options.apply;
    this.isEnabled = options.enabled ?? true;
    this.refreshRate = options.refreshRate ?? 60;
    const start = options.startLevel ?? (options.ladder ? this.ladder.length - 1 : defaults.startLevel);
    this.currentLevel = Math.min(this.ladder.length - 1, Math.max(0, start));
    this.interval = this.minInterval;
    this.settle = this.settleFrames;
    this.apply?.(this.scales);
  }

  /** The quality levels, cheapest first (see {@link QualityAutoscaler.setLadder}). */
  get ladder(): QualityLadder {
    return this.levels;
  }

  /**
   * Replaces the ladder (e.g. when GI is switched on at run time and the cascade resolution becomes
   * a lever), starts at `level` of the new one and forgets what was learned on the old one. The new
   * level's scales are applied even when its index equals the old one.
   */
  setLadder(ladder: QualityLadder, level: number): void {
    if (ladder.length === 0) throw new Error('three-sdf2d: QualityAutoscaler needs a non-empty ladder.');
    const previousLevel = this.currentLevel;
    this.levels = ladder;
    this.failed = null;
    this.knownGood = -1;
    this.retryAfter.clear();
    this.currentLevel = Math.min(ladder.length - 1, Math.max(0, Math.round(level)));
    this.settle = this.settleFrames;
    this.restartWindow(this.minInterval);
    const scales = this.scales;
    this.apply?.(scales);
    this.dispatchEvent({
      type: 'change',
      scales,
      level: this.currentLevel,
      previousLevel,
      fps: Number.NaN,
      reason: 'manual',
    });
  }

  /** Current level index into {@link ladder}. */
  get level(): number {
    return this.currentLevel;
  }

  /** Scales of the current level. */
  get scales(): QualityScales {
    return this.ladder[this.currentLevel] as QualityScales;
  }

  /** The last closed measurement window, or null before the first one. */
  get lastMeasurement(): QualityAutoscalerEventMap['measure'] | null {
    return this.last;
  }

  /** When false, frames are still measured (see {@link lastMeasurement}) but scales never change. */
  get enabled(): boolean {
    return this.isEnabled;
  }

  set enabled(value: boolean) {
    if (value && !this.isEnabled) this.restartWindow(this.minInterval);
    this.isEnabled = value;
  }

  /** Jumps to `level` (e.g. from a settings menu) and forgets what was learned. */
  setLevel(level: number): void {
    this.failed = null;
    this.knownGood = -1;
    this.change(Math.min(this.ladder.length - 1, Math.max(0, level)), Number.NaN, 'manual');
  }

  /** {@link FrameTimeListener}: call once per rendered frame. */
  addFrame(frameMs: number, nowMs: number): void {
    if (this.settle > 0) {
      this.settle -= 1;
      return;
    }
    this.window.add(frameMs, nowMs);
    if (this.window.count < this.minSamples) return;
    const elapsed = this.window.elapsed(nowMs);
    if (elapsed >= this.interval) {
      this.decide(this.measure(), nowMs, false);
    } else if (elapsed >= this.minInterval && nowMs - this.lastFastCheck >= this.minInterval / 2) {
      // Long windows are for fine decisions; a large deviation in the most recent frames is acted
      // on straight away (and only those frames count, so a change of load is not diluted).
      this.lastFastCheck = nowMs;
      // The last minInterval, stretched to hold minSamples frames when frames are slow.
      const since = Math.min(nowMs - this.minInterval, this.window.endBefore(this.minSamples));
      const fps = 1000 / this.window.percentile(this.percentileQ, since);
      const severe =
        fps < (this.targetFps - this.tolerance) * 0.8 || fps > (this.targetFps + this.tolerance) * 1.3;
      if (severe) this.decide(this.measure(since), nowMs, true);
    }
  }

  /** {@link FrameTimeListener}: drop the current window (tab was hidden, scene swapped). */
  discardWindow(_nowMs?: number): void {
    this.restartWindow(this.minInterval);
  }

  private measure(sinceMs = Number.NEGATIVE_INFINITY): QualityAutoscalerEventMap['measure'] {
    const frameMs = this.window.percentile(this.percentileQ, sinceMs);
    const m = {
      fps: 1000 / frameMs,
      frameMs,
      meanFps: this.window.meanFps(),
      level: this.currentLevel,
      samples: this.window.countSince(sinceMs),
    };
    this.last = m;
    this.dispatchEvent({ type: 'measure', ...m });
    return m;
  }

  private decide({ fps, frameMs }: { fps: number; frameMs: number }, nowMs: number, fast: boolean): void {
    if (!this.isEnabled) {
      this.restartWindow(this.interval);
      return;
    }
    const low = this.targetFps - this.tolerance;
    const high = this.targetFps + this.tolerance;
    const level = this.currentLevel;
    const loadIndex = frameMs / relativeCost(this.scales);
    if (fps < low) {
      if (this.knownGood >= level) this.knownGood = -1; // this level passed before: load went up
      if (!this.failed || level <= this.failed.level) {
        this.failed = { level, loadIndex, at: nowMs };
      }
      if (level === 0) {
        this.restartWindow(this.grow());
        return;
      }
      // Drop far enough that the (pixel-proportional) model reaches the target, at least one level,
      // but never below the highest level known to be fine.
      let next = level - 1;
      const cost = relativeCost(this.scales);
      while (next > 0 && (fps * cost) / relativeCost(this.ladder[next] as QualityScales) < this.targetFps)
        next--;
      next = Math.max(next, Math.min(this.knownGood, level - 1));
      this.change(next, fps, 'too-slow');
      return;
    }
    this.knownGood = Math.max(this.knownGood, level);
    const f = this.failed;
    if (f && f.level <= level) this.failed = null;
    if (fps < high) {
      this.restartWindow(fast ? this.interval : this.grow());
      return;
    }

    let reason: QualityChangeReason = 'headroom';
    if (f && this.failed) {
      const capped = fps >= 0.9 * this.refreshRate;
      if (loadIndex * LOAD_DROP_RATIO < f.loadIndex) {
        // The scene got clearly lighter since the level above failed: that failure is stale.
        this.failed = null;
        this.knownGood = -1;
        this.retryAfter.clear();
        reason = 'load-dropped';
      } else if (capped && level === f.level - 1) {
        // Vsync hides the load: retry the failed level now and then, backing off each time.
        const wait = this.retryAfter.get(f.level) ?? FIRST_RETRY_MS;
        if (nowMs - f.at >= wait) {
          this.retryAfter.set(f.level, Math.min(MAX_RETRY_MS, wait * 2));
          this.failed = null;
        }
      }
    }
    const top = this.failed ? this.failed.level - 1 : this.ladder.length - 1;
    if (level >= top) {
      this.restartWindow(fast ? this.interval : this.grow());
      return;
    }
    // Bisect toward the ceiling, but not past where the pessimistic model still predicts `low`.
    let next = level + Math.ceil((top - level) / 2);
    const cost = relativeCost(this.scales);
    while (next > level + 1 && (fps * cost) / relativeCost(this.ladder[next] as QualityScales) < low) next--;
    this.change(next, fps, reason);
  }

  private grow(): number {
    return Math.min(this.maxInterval, this.interval * 2);
  }

  private restartWindow(interval: number): void {
    this.interval = interval;
    this.window.clear();
  }

  private change(level: number, fps: number, reason: QualityChangeReason): void {
    const previousLevel = this.currentLevel;
    this.currentLevel = level;
    this.settle = this.settleFrames;
    this.restartWindow(this.minInterval);
    if (level === previousLevel) return;
    const scales = this.scales;
    this.apply?.(scales);
    this.dispatchEvent({ type: 'change', scales, level, previousLevel, fps, reason });
  }
}
