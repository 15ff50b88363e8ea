import { INPUT_HZ } from '@decla-red/game-core';
import type { MoveInput } from './predictor.js';

/**
 * Send pacing of the game client, so what reaches the server does not depend on the display:
 * inputs at most {@link INPUT_HZ} a second (changes in between are coalesced into the next send),
 * `view` sizes once a resize has settled.
 */

/** Resend an unchanged input this often, so a lost or throttled one is repaired. */
export const INPUT_REPEAT_MS = 200;

/** Options of {@link InputPacer}. */
export interface InputPacerOptions {
  /** Most sends per second. @defaultValue {@link INPUT_HZ} (40) */
  rateHz?: number;
  /** Resend an unchanged input after this long. @defaultValue {@link INPUT_REPEAT_MS} */
  repeatMs?: number;
}

/** Rounds the fields as the key that decides whether an input changed (what the server can tell apart). */
function keyOf(input: MoveInput): string {
  return `${input.moveX.toFixed(2)},${input.moveY.toFixed(2)},${input.aimX.toFixed(2)},${input.aimY.toFixed(2)},${input.shoot}`;
}

/**
 * Decides, frame by frame, whether the newest input goes out. Time is cut into fixed slots of
 * 1000 / rate ms; at most one send per slot, so at 144 or 240 frames a second the client still
 * sends at most `rate` inputs, and the newest state of the slot is the one sent.
 *
 * @example
 * ```ts
 * const pacer = new InputPacer();
 * // every animation frame:
 * const due = pacer.offer(performance.now(), input);
 * if (due) room.send('input', { seq: ++seq, ...due });
 * ```
 */
export class InputPacer {
  private readonly slotMs: number;
  private readonly repeatMs: number;
  private lastSlot = Number.NEGATIVE_INFINITY;
  private lastKey = '';
  private lastSentAt = Number.NEGATIVE_INFINITY;

  constructor(options: InputPacerOptions = {}) {
    this.slotMs = 1000 / (options.rateHz ?? INPUT_HZ);
    this.repeatMs = options.repeatMs ?? INPUT_REPEAT_MS;
  }

  /** Offers the input of the frame at `now` (ms); returns it when it is to be sent now, else null. */
  offer(now: number, input: MoveInput): MoveInput | null {
    const slot = Math.floor(now / this.slotMs);
    if (slot <= this.lastSlot) return null;
    const key = keyOf(input);
    if (key === this.lastKey && now - this.lastSentAt < this.repeatMs) return null;
    this.lastSlot = slot;
    this.lastKey = key;
    this.lastSentAt = now;
    return input;
  }

  /** Forgets what was sent (after a reconnection the server knows nothing of it). */
  reset(): void {
    this.lastSlot = Number.NEGATIVE_INFINITY;
    this.lastKey = '';
    this.lastSentAt = Number.NEGATIVE_INFINITY;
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
