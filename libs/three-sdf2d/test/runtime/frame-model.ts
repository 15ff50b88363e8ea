import type { QualityAutoscaler } from '../../src/runtime/autoscaler.js';
import type { QualityScales } from '../../src/runtime/quality-ladder.js';
import { seededRandom } from '../random.js';

/**
 * Synthetic GPU: frame time = overhead + load × pixel cost, capped below by vsync, with ±jitter.
 * The weights deliberately differ from the autoscaler's own cost model (0.5 / 0.5, no overhead)
 * so the tests show it copes with a wrong model.
 */
export interface FrameModel {
  overheadMs: number;
  /** Milliseconds at scale 1/1 and load 1. */
  fullMs: number;
  distanceWeight: number;
  lightsWeight: number;
  jitter: number;
  vsyncMs: number;
}

export const defaultModel: FrameModel = {
  overheadMs: 3,
  fullMs: 100,
  distanceWeight: 0.3,
  lightsWeight: 0.7,
  jitter: 0.1,
  vsyncMs: 1000 / 60,
};

/** Noise-free frame time at `scales` under `load`, times `jitterFactor`. */
export function frameMs(m: FrameModel, s: QualityScales, load: number, jitterFactor = 1): number {
  const pixels = m.distanceWeight * s.distanceScale ** 2 + m.lightsWeight * s.lightsScale ** 2;
  return Math.max(m.vsyncMs, (m.overheadMs + load * m.fullMs * pixels) * jitterFactor);
}

/** Deterministic pseudo-random numbers in [0, 1): the tests' one seeded PRNG. */
export const lcg = seededRandom;

export interface SimResult {
  /** Time (s), level and reason of every change. */
  changes: Array<{ t: number; level: number; reason: string }>;
  /** Level at the end. */
  level: number;
}

/** A simulated clock driving one autoscaler; successive runs continue the same timeline. */
export class Simulation {
  nowMs = 0;
  private readonly rand: () => number;
  private changes: SimResult['changes'] = [];

  constructor(
    readonly autoscaler: QualityAutoscaler,
    readonly model: FrameModel = defaultModel,
    seed = 1,
  ) {
    this.rand = lcg(seed);
    autoscaler.addEventListener('change', (e) =>
      this.changes.push({ t: this.nowMs / 1000, level: e.level, reason: e.reason }),
    );
  }

  /** Renders frames for `seconds` under `load(t)` (t in seconds since the simulation began). */
  run(seconds: number, load: (t: number) => number): SimResult {
    this.changes = [];
    const end = this.nowMs + seconds * 1000;
    while (this.nowMs < end) {
      const jitter = 1 + this.model.jitter * (2 * this.rand() - 1);
      const ms = frameMs(this.model, this.autoscaler.scales, load(this.nowMs / 1000), jitter);
      this.nowMs += ms;
      this.autoscaler.addFrame(ms, this.nowMs);
    }
    return { changes: this.changes, level: this.autoscaler.level };
  }
}

/** One-shot {@link Simulation} from t = 0. */
export function simulate(
  autoscaler: QualityAutoscaler,
  seconds: number,
  load: (t: number) => number,
  model: FrameModel = defaultModel,
  seed = 1,
): SimResult {
  return new Simulation(autoscaler, model, seed).run(seconds, load);
}

/** Frame rate at `level` from the model, at the worst (`+jitter`) or best (`-jitter`) end. */
export function modelFps(
  a: QualityAutoscaler,
  level: number,
  load: number,
  worst: boolean,
  m = defaultModel,
): number {
  const s = a.ladder[level];
  if (!s) return Number.NaN;
  return 1000 / frameMs(m, s, load, worst ? 1 + m.jitter : 1 - m.jitter);
}

/** Number of times the direction of level changes flips in `changes`. */
export function reversals(changes: SimResult['changes'], startLevel: number): number {
  let prev = startLevel;
  let dir = 0;
  let flips = 0;
  for (const c of changes) {
    const d = Math.sign(c.level - prev);
    if (d !== 0 && dir !== 0 && d !== dir) flips++;
    if (d !== 0) dir = d;
    prev = c.level;
  }
  return flips;
}
