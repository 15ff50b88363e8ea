import type { InputFrame } from '../protocol/messages.js';
import { INPUT_HZ } from '../rules/constants.js';

/**
 * Most frames a stream holds back. Frames that arrive in a bunch (late packets, jitter) are played
 * one per input step; beyond this backlog the oldest are skipped, so the queue never adds more
 * than 2 input steps (50 ms) of delay.
 */
export const INPUT_MAX_BACKLOG = 2;

/** A frame this many steps (10 s) behind the last applied one means the client restarted its count. */
const RESYNC_STEPS = 10 * INPUT_HZ;

/** Physics steps per input step: 5 at 200 Hz physics and 40 Hz input. */
export function ticksPerInput(stepHz: number): number {
  return Math.max(1, Math.round(stepHz / INPUT_HZ));
}

/** True when uint32 `a` comes after `b` (half the range ahead counts as newer; seq wraps). */
export function seqAfter(a: number, b: number): boolean {
  const d = (a - b) >>> 0;
  return d !== 0 && d < 0x80000000;
}

/**
 * One player's input stream on the server: the frames of {@link InputMessage}s, de-duplicated by
 * `seq` (each message repeats the two frames before its newest), kept in order and handed out one
 * per input step by {@link next}. A lost or late message changes nothing as long as one of the
 * next two arrives; frames older than the last one applied are dropped.
 */
export class InputStream {
  private lastSeq = -1;
  private readonly pending: InputFrame[] = [];
  /** Frames accepted, duplicates dropped, frames skipped to bound the backlog (diagnostics). */
  accepted = 0;
  duplicates = 0;
  skipped = 0;

  constructor(private readonly maxBacklog = INPUT_MAX_BACKLOG) {}

  /** Frames waiting for their input step. */
  get backlog(): number {
    return this.pending.length;
  }

  /** Seq of the frame applied last, or -1 before the first. */
  get applied(): number {
    return this.lastSeq;
  }

  /** Takes a message's frames; returns how many were new. */
  offer(frames: readonly InputFrame[]): number {
    let added = 0;
    for (const frame of frames) {
      if (this.lastSeq >= 0 && !seqAfter(frame.seq, this.lastSeq)) {
        if ((this.lastSeq - frame.seq) >>> 0 <= RESYNC_STEPS) {
          this.duplicates++;
          continue;
        }
        // Far behind: a client that counts from 0 again (a restarted third-party client).
        this.lastSeq = -1;
        this.pending.length = 0;
      }
      let at = this.pending.length;
      while (at > 0 && seqAfter((this.pending[at - 1] as InputFrame).seq, frame.seq)) at--;
      const before = this.pending[at - 1];
      if (before !== undefined && before.seq === frame.seq) {
        this.duplicates++;
        continue;
      }
      this.pending.splice(at, 0, frame);
      added++;
    }
    this.accepted += added;
    return added;
  }

  /**
   * The frame for this input step, or null when none arrived (the player's last input holds).
   * Over the backlog the older frames are skipped; a pulled trigger in one of them is kept (with
   * its view), so a skip never loses a shot.
   */
  next(): InputFrame | null {
    let trigger: InputFrame | null = null;
    while (this.pending.length > this.maxBacklog + 1) {
      const old = this.pending.shift() as InputFrame;
      if ((old.shoot || old.shot !== undefined) && trigger === null) trigger = old;
      this.skipped++;
    }
    let frame = this.pending.shift();
    if (frame === undefined) return null;
    if (trigger !== null && frame.shot === undefined && !frame.shoot) {
      frame = { ...frame, shoot: trigger.shoot, shot: trigger.shot, viewTick: trigger.viewTick };
    }
    this.lastSeq = frame.seq;
    return frame;
  }

  /** Forgets pending frames (the player left or dropped); the seq order is kept. */
  clear(): void {
    this.pending.length = 0;
  }
}
