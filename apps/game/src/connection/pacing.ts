import { INPUT_HZ, INPUT_REDUNDANCY, type InputFrame, type InputMessage } from '@decla-red/game-core';

/**
 * Send pacing of the game client, so what reaches the server does not depend on the display:
 * one input frame per input step ({@link INPUT_HZ}, 40 a second), each message carrying the newest
 * {@link INPUT_REDUNDANCY} frames; `view` sizes once a resize has settled.
 */

/** Options of {@link InputPacer}. */
export interface InputPacerOptions {
  /** Input steps per second. @defaultValue {@link INPUT_HZ} (40) */
  rateHz?: number;
}

/**
 * Cuts time into input steps of 1000 / rate ms and produces one {@link InputFrame} per step, the
 * input of the first display frame in it (the changes of a 144 or 240 Hz display within a step are
 * coalesced). Steps a slow display skipped (30 fps) get frames of the same input, so the server
 * plays every step. Each returned message repeats the two frames before the newest: one lost or
 * throttled message costs nothing.
 *
 * @example
 * ```ts
 * const pacer = new InputPacer();
 * // every animation frame:
 * const message = pacer.offer(performance.now(), input);
 * if (message) room.send('input', message);
 * ```
 */
export class InputPacer {
  private readonly stepMs: number;
  private lastStep = Number.NEGATIVE_INFINITY;
  private nextSeq = 0;
  private readonly recent: InputFrame[] = [];
  private shot: { id: number; viewTick: number } | undefined;

  constructor(options: InputPacerOptions = {}) {
    this.stepMs = 1000 / (options.rateHz ?? INPUT_HZ);
  }

  /** Seq the next frame gets. */
  get seq(): number {
    return this.nextSeq;
  }

  /**
   * Offers the input of the display frame at `now` (ms; its `seq`, `viewTick` and `shot` are
   * ignored: the pacer sets them) and the server tick its screen shows
   * (`viewTick`, for lag compensation; NaN: unknown); returns the message due now, else null. A
   * shot queued with {@link fire} goes with the next frame.
   */
  offer(now: number, input: InputFrame, viewTick = Number.NaN): InputMessage | null {
    const step = Math.floor(now / this.stepMs);
    if (step <= this.lastStep) return null;
    const count = Number.isFinite(this.lastStep) ? Math.min(INPUT_REDUNDANCY, step - this.lastStep) : 1;
    this.lastStep = step;
    const { moveX, moveY, aimX, aimY, shoot } = input;
    for (let i = 0; i < count; i++) {
      const frame: InputFrame = { seq: this.nextSeq, moveX, moveY, aimX, aimY, shoot };
      // A predicted shot rides on the newest frame, with the view of the moment it was fired.
      const shot = this.shot !== undefined && i === count - 1 ? this.shot : undefined;
      const view = shot ? shot.viewTick : viewTick;
      if (view >= 0) frame.viewTick = Math.round(view * 10) / 10;
      if (shot) frame.shot = shot.id;
      this.recent.push(frame);
      this.nextSeq = (this.nextSeq + 1) >>> 0;
    }
    this.shot = undefined;
    if (this.recent.length > INPUT_REDUNDANCY) this.recent.splice(0, this.recent.length - INPUT_REDUNDANCY);
    return { frames: this.recent.slice() };
  }

  /** Queues a shot the client predicted (its id, the tick its screen showed); the next frame carries it. */
  fire(shotId: number, viewTick = Number.NaN): void {
    this.shot = { id: shotId, viewTick };
  }

  /** Forgets the repeated frames (a new connection); the seq keeps counting, as the server's stream does. */
  reset(): void {
    this.lastStep = Number.NEGATIVE_INFINITY;
    this.recent.length = 0;
  }
}

/** Wait for a size to hold this long before sending it. */
export const VIEW_SETTLE_MS = 150;
/** During a long drag, still send the current size this often. */
export const VIEW_MAX_WAIT_MS = 1000;

/**
 * Debounces the `view` size: the first size goes out at once; later changes once they have held
 * for {@link VIEW_SETTLE_MS}, or every {@link VIEW_MAX_WAIT_MS} during a drag that never settles.
 * A resize drag of a few seconds so sends 1–4 messages instead of one per frame.
 */
export class ViewDebouncer {
  private sentKey = '';
  private pendingKey = '';
  private pendingSince = 0;
  private waitingSince = Number.NaN;

  constructor(
    private readonly settleMs = VIEW_SETTLE_MS,
    private readonly maxWaitMs = VIEW_MAX_WAIT_MS,
  ) {}

  /** Offers the frame's view size at `now`; returns the size to send now (rounded), else null. */
  offer(now: number, width: number, height: number): { width: number; height: number } | null {
    const size = { width: Math.round(width), height: Math.round(height) };
    const key = `${size.width}x${size.height}`;
    if (key === this.sentKey) {
      this.pendingKey = '';
      this.waitingSince = Number.NaN;
      return null;
    }
    if (key !== this.pendingKey) {
      this.pendingKey = key;
      this.pendingSince = now;
      if (Number.isNaN(this.waitingSince)) this.waitingSince = now;
    }
    const first = this.sentKey === '';
    const settled = now - this.pendingSince >= this.settleMs;
    const waitedTooLong = now - this.waitingSince >= this.maxWaitMs;
    if (!first && !settled && !waitedTooLong) return null;
    this.sentKey = key;
    this.pendingKey = '';
    this.waitingSince = Number.NaN;
    return size;
  }

  /** Forgets the sent size, so the next offer sends at once (after a reconnection). */
  reset(): void {
    this.sentKey = '';
    this.pendingKey = '';
    this.waitingSince = Number.NaN;
  }
}
