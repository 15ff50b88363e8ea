/**
 * Client-side prediction of the player's own character with error-feedback reconciliation.
 *
 * The character is stepped locally from local input every frame (through a {@link Stepper}, in the
 * game the deterministic game-core simulation). Each authoritative state arriving from the server
 * describes the character as it was one round trip ago (the server had our inputs up to then), so it
 * is compared with our own prediction of that moment, kept in a short history. A share of the error
 * is fed back into the simulated body (which filters out network jitter); the rendered position is
 * kept continuous with an offset that decays over `smoothingMs`, so corrections never show as a jump.
 * Errors beyond `snapDistance` (respawn, teleport) snap as decla.red did.
 */

import type { InputFrame } from '@decla-red/game-core';

/** Kinematic state of the predicted body that the server also reports. */
export interface BodyState {
  x: number;
  y: number;
  vx: number;
  vy: number;
  angle: number;
}

/** A local model of the character that can be stepped and corrected. */
export interface Stepper {
  /** Current state (read after `advance`). */
  readonly state: Readonly<BodyState>;
  /** Replaces the body with an authoritative state (circles at rest around it). */
  reset(state: Readonly<BodyState>): void;
  /** Shifts the body (and all its parts) by a position and velocity correction. */
  nudge(dx: number, dy: number, dvx: number, dvy: number): void;
  /** Advances by `ms` milliseconds of input (fixed steps inside, carry kept). */
  advance(input: InputFrame, ms: number): void;
}

/** Options of {@link Predictor}. */
export interface PredictorOptions {
  /** Errors longer than this reset the body to the server's (decla.red: 200). @defaultValue 200 */
  snapDistance?: number;
  /** Share of each measured error applied to the body. @defaultValue 0.3 */
  gain?: number;
  /** Time constant of the visual offset decay. @defaultValue 120 */
  smoothingMs?: number;
  /** History kept for matching server states (ms). @defaultValue 2000 */
  historyMs?: number;
  /**
   * Fastest the drawn character may drift toward the corrected one (world units per second); keeps
   * a large correction from showing as a slide. @defaultValue 150
   */
  maxCorrectionSpeed?: number;
}

interface HistoryEntry {
  time: number;
  x: number;
  y: number;
  vx: number;
  vy: number;
}

/** Rendered pose of the predicted character. */
export interface PredictedPose {
  x: number;
  y: number;
  angle: number;
}

export class Predictor {
  private readonly snapDistance: number;
  private readonly gain: number;
  private readonly smoothingMs: number;
  private readonly historyMs: number;
  private readonly maxCorrectionSpeed: number;
  private readonly history: HistoryEntry[] = [];
  private offsetX = 0;
  private offsetY = 0;
  private lastTime = Number.NaN;
  private started = false;
  /** Last measured error length (world units), for diagnostics. */
  lastError = 0;
  /** Number of snaps since start. */
  snaps = 0;

  constructor(
    readonly stepper: Stepper,
    options: PredictorOptions = {},
  ) {
    this.snapDistance = options.snapDistance ?? 200;
    this.gain = options.gain ?? 0.3;
    this.smoothingMs = options.smoothingMs ?? 120;
    this.historyMs = options.historyMs ?? 2000;
    this.maxCorrectionSpeed = options.maxCorrectionSpeed ?? 150;
  }

  /** Current visual offset (rendered minus simulated position), world units. */
  get offset(): { x: number; y: number } {
    return { x: this.offsetX, y: this.offsetY };
  }

  /**
   * What an offset of `length` fades to over `dtMs`: exponentially over `smoothingMs`, never faster
   * than `maxCorrectionSpeed`. Own shots carry the drawn offset they left with by the same law, so
   * they stay at the drawn muzzle (shot-predictor.ts).
   */
  fadedLength(length: number, dtMs: number): number {
    const dt = Math.max(0, dtMs);
    const fade = Math.min(
      length * (1 - Math.exp(-dt / this.smoothingMs)),
      (this.maxCorrectionSpeed * dt) / 1000,
    );
    return length - fade;
  }

  /** True once the first server state placed the body. */
  get active(): boolean {
    return this.started;
  }

  /** Steps the local body up to `now` (ms) with `input` and records the prediction. */
  advance(now: number, input: InputFrame): void {
    if (!this.started) return;
    const dt = Number.isNaN(this.lastTime) ? 0 : Math.min(250, Math.max(0, now - this.lastTime));
    this.lastTime = now;
    if (dt > 0) this.stepper.advance(input, dt);
    const length = Math.hypot(this.offsetX, this.offsetY);
    if (length > 0) {
      const k = this.fadedLength(length, dt) / length;
      this.offsetX *= k;
      this.offsetY *= k;
    }
    const s = this.stepper.state;
    this.history.push({ time: now, x: s.x, y: s.y, vx: s.vx, vy: s.vy });
    while (this.history.length > 2 && (this.history[0] as HistoryEntry).time < now - this.historyMs) {
      this.history.shift();
    }
  }

  /**
   * Takes an authoritative state received at `now`; `rttMs` is the measured round trip. Returns the
   * error between the server and our prediction of the same moment.
   */
  reconcile(now: number, server: Readonly<BodyState>, rttMs: number): number {
    if (!this.started) {
      this.hardReset(now, server);
      return 0;
    }
    const past = this.predictedAt(now - rttMs);
    const ex = server.x - past.x;
    const ey = server.y - past.y;
    const error = Math.hypot(ex, ey);
    this.lastError = error;
    if (error > this.snapDistance) {
      this.snaps++;
      this.hardReset(now, server);
      return error;
    }
    const cx = ex * this.gain;
    const cy = ey * this.gain;
    const cvx = (server.vx - past.vx) * this.gain;
    const cvy = (server.vy - past.vy) * this.gain;
    this.stepper.nudge(cx, cy, cvx, cvy);
    // The rendered pose stays where it was; the offset fades out over the smoothing time.
    this.offsetX -= cx;
    this.offsetY -= cy;
    for (const h of this.history) {
      h.x += cx;
      h.y += cy;
      h.vx += cvx;
      h.vy += cvy;
    }
    return error;
  }

  /** Pose to draw: the simulated body plus the decaying correction offset. */
  pose(out: PredictedPose): PredictedPose {
    const s = this.stepper.state;
    out.x = s.x + this.offsetX;
    out.y = s.y + this.offsetY;
    out.angle = s.angle;
    return out;
  }

  /** Forgets the prediction (death, new round, reconnection); the next server state restarts it. */
  stop(): void {
    this.started = false;
    this.history.length = 0;
    this.offsetX = 0;
    this.offsetY = 0;
    this.lastTime = Number.NaN;
  }

  private hardReset(now: number, server: Readonly<BodyState>): void {
    this.stepper.reset(server);
    this.started = true;
    this.history.length = 0;
    this.offsetX = 0;
    this.offsetY = 0;
    this.lastTime = now;
    this.history.push({ time: now, x: server.x, y: server.y, vx: server.vx, vy: server.vy });
  }

  /** Predicted state at `time`, linearly interpolated in the history. */
  private predictedAt(time: number): HistoryEntry {
    const h = this.history;
    const first = h[0] as HistoryEntry;
    if (time <= first.time) return first;
    for (let i = h.length - 1; i > 0; i--) {
      const a = h[i - 1] as HistoryEntry;
      const b = h[i] as HistoryEntry;
      if (a.time <= time) {
        const span = b.time - a.time;
        const f = span > 0 ? Math.min(1, (time - a.time) / span) : 1;
        return {
          time,
          x: a.x + (b.x - a.x) * f,
          y: a.y + (b.y - a.y) * f,
          vx: a.vx + (b.vx - a.vx) * f,
          vy: a.vy + (b.vy - a.vy) * f,
        };
      }
    }
    return h[h.length - 1] as HistoryEntry;
  }
}
