import { INPUT_HZ, PATCH_HZ, PHYSICS_HZ } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { INPUT_REPEAT_MS, InputPacer, VIEW_MAX_WAIT_MS, VIEW_SETTLE_MS, ViewDebouncer } from './pacing.js';
import type { MoveInput } from './predictor.js';

/** A mouse sweeping the aim: a different input every frame. */
const sweeping = (frame: number): MoveInput => ({
  moveX: 1,
  moveY: 0,
  aimX: Math.cos(frame / 20),
  aimY: Math.sin(frame / 20),
  shoot: frame % 30 < 5,
});

/** Runs the pacer over `seconds` of frames at `fps`; returns the send times and the last input sent. */
function run(fps: number, seconds: number, input: (frame: number) => MoveInput) {
  const pacer = new InputPacer();
  const sends: number[] = [];
  let last: MoveInput | null = null;
  for (let frame = 0; frame < fps * seconds; frame++) {
    const now = 1000 + (frame * 1000) / fps;
    const due = pacer.offer(now, input(frame));
    if (due) {
      sends.push(now);
      last = due;
    }
  }
  return { sends, last };
}

/** Most sends in any window of `ms`. */
function peak(times: number[], ms: number): number {
  let best = 0;
  for (let i = 0, j = 0; i < times.length; i++) {
    while ((times[i] ?? 0) - (times[j] ?? 0) >= ms) j++;
    best = Math.max(best, i - j + 1);
  }
  return best;
}

describe('INPUT_HZ', () => {
  it('is 30–60 Hz and lands on whole physics steps and patches', () => {
    expect(INPUT_HZ).toBeGreaterThanOrEqual(30);
    expect(INPUT_HZ).toBeLessThanOrEqual(60);
    expect(PHYSICS_HZ % INPUT_HZ).toBe(0);
    expect(INPUT_HZ % PATCH_HZ).toBe(0);
  });
});

describe('InputPacer', () => {
  it.each([60, 144, 240, 360])('at %i fps sends at most INPUT_HZ inputs a second', (fps) => {
    const { sends } = run(fps, 10, sweeping);
    expect(sends.length / 10).toBeLessThanOrEqual(INPUT_HZ + 0.1);
    expect(peak(sends, 1000)).toBeLessThanOrEqual(INPUT_HZ + 1);
    // Input that changes every frame goes out in (nearly) every slot.
    expect(sends.length / 10).toBeGreaterThan(Math.min(fps, INPUT_HZ) * 0.9);
  });

  it('coalesces the changes within a slot into the newest one', () => {
    const pacer = new InputPacer();
    expect(pacer.offer(0, sweeping(0))).toEqual(sweeping(0));
    // Four more frames of a 240 Hz display in the same 25 ms slot: held back.
    for (let f = 1; f <= 4; f++) expect(pacer.offer((f * 1000) / 240, sweeping(f))).toBeNull();
    // The next slot sends the frame's input, not a stale one.
    expect(pacer.offer(25, sweeping(6))).toEqual(sweeping(6));
  });

  it('sends a change that came last in a slot with the next slot, so the final state is never lost', () => {
    const pacer = new InputPacer();
    const still = { ...sweeping(0), shoot: false };
    const fire = { ...still, shoot: true };
    expect(pacer.offer(0, still)).toEqual(still);
    expect(pacer.offer(10, fire)).toBeNull();
    expect(pacer.offer(26, fire)).toEqual(fire);
  });

  it('sends nothing while the input holds, except a repeat every 200 ms', () => {
    const hold = { moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: false };
    const { sends } = run(144, 10, () => hold);
    expect(sends.length).toBeGreaterThanOrEqual((10 * 1000) / (INPUT_REPEAT_MS + 25) - 1);
    expect(sends.length).toBeLessThanOrEqual((10 * 1000) / INPUT_REPEAT_MS + 1);
  });

  it('ignores changes below what the key rounds away (no send for jitter)', () => {
    const pacer = new InputPacer();
    const a = { moveX: 0.5, moveY: 0, aimX: 1, aimY: 0, shoot: false };
    pacer.offer(0, a);
    expect(pacer.offer(50, { ...a, aimX: 1.001 })).toBeNull();
    expect(pacer.offer(75, { ...a, aimX: 0.9 })).not.toBeNull();
  });

  it('sends at once after a reset (reconnection)', () => {
    const pacer = new InputPacer();
    const hold = sweeping(0);
    pacer.offer(0, hold);
    expect(pacer.offer(30, hold)).toBeNull();
    pacer.reset();
    expect(pacer.offer(31, hold)).toEqual(hold);
  });
});

describe('ViewDebouncer', () => {
  it('sends the first size at once and then nothing while it holds', () => {
    const views = new ViewDebouncer();
    expect(views.offer(0, 3840.4, 2160.6)).toEqual({ width: 3840, height: 2161 });
    for (let t = 1; t < 5000; t += 7) expect(views.offer(t, 3840, 2161)).toBeNull();
  });

  it('turns a 3 s resize drag at 144 Hz into a handful of messages ending on the final size', () => {
    const views = new ViewDebouncer();
    views.offer(0, 1000, 1000);
    const sent: { at: number; width: number }[] = [];
    const frame = 1000 / 144;
    let t = 100;
    for (let i = 0; i < 432; i++, t += frame) {
      const size = views.offer(t, 1000 + i, 800 + i / 2);
      if (size) sent.push({ at: t, width: size.width });
    }
    // Drag over: the final size holds.
    for (let end = t + VIEW_SETTLE_MS + 50; t < end; t += frame) {
      const size = views.offer(t, 1431, 800 + 431 / 2);
      if (size) sent.push({ at: t, width: size.width });
    }
    expect(sent.length).toBeGreaterThanOrEqual(3);
    expect(sent.length).toBeLessThanOrEqual(Math.ceil(3000 / VIEW_MAX_WAIT_MS) + 1);
    expect(sent.at(-1)?.width).toBe(1431);
  });

  it('sends a size once it has held for the settle time', () => {
    const views = new ViewDebouncer();
    views.offer(0, 100, 100);
    expect(views.offer(1000, 200, 100)).toBeNull();
    expect(views.offer(1000 + VIEW_SETTLE_MS - 1, 200, 100)).toBeNull();
    expect(views.offer(1000 + VIEW_SETTLE_MS, 200, 100)).toEqual({ width: 200, height: 100 });
    // Back to the sent size before settling: nothing to send.
    expect(views.offer(2000, 300, 100)).toBeNull();
    expect(views.offer(2010, 200, 100)).toBeNull();
    expect(views.offer(3000, 200, 100)).toBeNull();
  });

  it('sends at once after a reset (reconnection)', () => {
    const views = new ViewDebouncer();
    views.offer(0, 100, 100);
    views.reset();
    expect(views.offer(1, 100, 100)).toEqual({ width: 100, height: 100 });
  });
});
