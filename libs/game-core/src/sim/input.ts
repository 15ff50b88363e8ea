import type { InputFrame } from '../protocol/messages.js';
import type { InputStream } from './input-stream.js';
import { acceptRewind, type RewindWindow } from './rewind-window.js';

/** What {@link applyInput} writes: the input fields of a character. */
export interface InputTarget {
  moveX: number;
  moveY: number;
  aimX: number;
  aimY: number;
  shoot: boolean;
  shootOnce: boolean;
  rewindTicks: number;
  pendingShotId: number;
  /** The server's window for this player's claimed view age (null: only the hard bound). */
  readonly rewindWindow?: RewindWindow | null;
}

/**
 * The one way an {@link InputFrame} reaches a character, used by the server's simulation at each
 * input step (from the character's queue, `Simulation.queueInputs`) and by the client's predictor
 * every display frame (`Simulation.setInput`). Non-finite numbers count as 0; movement is clamped
 * to length 1; the aim is normalised, and a zero aim keeps the last one (the only place that rule
 * lives: controls send a zero aim when they have none). With a `viewTick`, shots rewind their
 * targets to that tick, `tick − viewTick` steps clamped to [0, `maxRewindTicks`]; with a
 * `rewindWindow`, a claim outside it is replaced by the window's expected age ({@link acceptRewind}).
 * A `shot` id fires once, tagged with it. Returns true when the claim was replaced.
 */
export function applyInput(
  ch: InputTarget,
  frame: InputFrame,
  tick: number,
  maxRewindTicks: number,
  msPerTick = 0,
): boolean {
  const mx = Number.isFinite(frame.moveX) ? frame.moveX : 0;
  const my = Number.isFinite(frame.moveY) ? frame.moveY : 0;
  const ml = Math.hypot(mx, my);
  ch.moveX = ml > 1 ? mx / ml : mx;
  ch.moveY = ml > 1 ? my / ml : my;
  const ax = Number.isFinite(frame.aimX) ? frame.aimX : 0;
  const ay = Number.isFinite(frame.aimY) ? frame.aimY : 0;
  const al = Math.hypot(ax, ay);
  if (al > 1e-9) {
    ch.aimX = ax / al;
    ch.aimY = ay / al;
  }
  ch.shoot = frame.shoot === true;
  const view = frame.viewTick;
  const claimed = view !== undefined && Number.isFinite(view) ? tick - view : undefined;
  let lag = claimed === undefined ? 0 : Math.round(claimed);
  let replaced = false;
  const window = ch.rewindWindow;
  if (claimed !== undefined && window && msPerTick > 0) {
    const accepted = acceptRewind(
      claimed * msPerTick,
      window.expectedMs,
      window.marginMs,
      maxRewindTicks * msPerTick,
    );
    lag = Math.round(accepted.ms / msPerTick);
    replaced = accepted.outside;
  }
  ch.rewindTicks = Math.min(maxRewindTicks, Math.max(0, lag));
  if (frame.shot !== undefined && frame.shot > 0) {
    ch.pendingShotId = frame.shot;
    ch.shootOnce = true;
  }
  return replaced;
}

/**
 * An input step: the next queued frame of every human whose frame arrived, applied with
 * {@link applyInput} (the others keep their last input). Bots have no queue. Returns how many
 * claimed view ages were replaced by their player's rewind window.
 */
export function applyQueuedInputs(
  characters: readonly (InputTarget & { readonly isBot: boolean; readonly inputs: InputStream })[],
  tick: number,
  maxRewindTicks: number,
  msPerTick: number,
): number {
  let replaced = 0;
  for (const ch of characters) {
    if (ch.isBot) continue;
    const frame = ch.inputs.next();
    if (frame !== null && applyInput(ch, frame, tick, maxRewindTicks, msPerTick)) replaced++;
  }
  return replaced;
}
