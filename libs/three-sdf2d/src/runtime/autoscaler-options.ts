import type { QualityLadder, QualityScales } from './quality-ladder.js';

/** Why the autoscaler changed the quality level. */
export type QualityChangeReason = 'too-slow' | 'headroom' | 'load-dropped' | 'manual';

/** Events of {@link QualityAutoscaler}. */
export interface QualityAutoscalerEventMap {
  /** Quality changed; `scales` is what was applied. */
  change: {
    scales: QualityScales;
    level: number;
    previousLevel: number;
    /** Frame rate (from the percentile frame time) that led to the decision; NaN for manual. */
    fps: number;
    reason: QualityChangeReason;
  };
  /** A measurement window closed. */
  measure: { fps: number; frameMs: number; meanFps: number; level: number; samples: number };
}

/** Options of {@link QualityAutoscaler}. Defaults are sdf-2d's policy. */
export interface QualityAutoscalerOptions {
  /** @defaultValue 30 */
  targetFps?: number;
  /** Dead band around the target: no change while fps is within ±tolerance. @defaultValue 5 */
  tolerance?: number;
  /** Frame-time quantile the decision is based on. @defaultValue 0.9 */
  percentile?: number;
  /** First (and shortest) measurement window, ms. @defaultValue 500 */
  minInterval?: number;
  /** Windows double while nothing changes, up to this, ms. @defaultValue 10000 */
  maxInterval?: number;
  /** Fewest frames a window needs before deciding. @defaultValue 5 */
  minSamples?: number;
  /**
   * Frames ignored at the start (shader compilation) and after each change (targets are
   * reallocated, the GPU catches up). @defaultValue 2
   */
  settleFrames?: number;
  /** Levels from cheapest to most expensive. @defaultValue {@link createQualityLadder}() */
  ladder?: QualityLadder;
  /** Index into `ladder` to start at. @defaultValue the 0.33 / 1 level of the default ladder; the last level of a custom one */
  startLevel?: number;
  /** Receives the scales whenever they change, and once at construction. */
  apply?: (scales: QualityScales) => void;
  /**
   * Display refresh rate. A frame rate near it is vsync-capped and says nothing about load, so a
   * failed level above such a level is retried on a doubling timer instead. @defaultValue 60
   */
  refreshRate?: number;
  /** @defaultValue true */
  enabled?: boolean;
}
