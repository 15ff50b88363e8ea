import { INPUT_HZ, type InputFrame, inputFrame, PATCH_HZ, PHYSICS_HZ } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { InputPacer, VIEW_MAX_WAIT_MS, VIEW_SETTLE_MS, ViewDebouncer } from './pacing.js';

/** A mouse sweeping the aim: a different input every frame. */
const sweeping = (frame: number): InputFrame => ({
  seq: 0,
  moveX: 1,
  moveY: 0,
  aimX: Math.cos(frame / 20),
  aimY: Math.sin(frame / 20),
  shoot: frame % 30 < 5,
});

/** Runs the pacer over `seconds` of frames at `fps`; returns the send times and every frame sent. */
function run(fps: number, seconds: number, input: (frame: number) => InputFrame) {
  const pacer = new InputPacer();
  const sends: number[] = [];
  const frames = new Map<number, InputFrame>();
  let largest = 0;
  for (let frame = 0; frame < fps * seconds; frame++) {
    const now = 1000 + (frame * 1000) / fps;
    const due = pacer.offer(now, input(frame));
    if (due) {
      sends.push(now);
      largest = Math.max(largest, JSON.stringify(due).length);
      for (const f of due.frames) {
        const seen = frames.get(f.seq);
        // A repeated frame is the same frame.
        if (seen) expect(seen).toEqual(f);
        frames.set(f.seq, f);
      }
    }
  }
  return { sends, frames, largest };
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
  it.each([60, 144, 240, 360])('at %i fps sends one message per input step, INPUT_HZ a second', (fps) => {
    const { sends, frames, largest } = run(fps, 10, sweeping);
    expect(sends.length / 10).toBeLessThanOrEqual(INPUT_HZ + 0.1);
    expect(sends.length / 10).toBeGreaterThan(INPUT_HZ - 0.2);
    expect(peak(sends, 1000)).toBeLessThanOrEqual(INPUT_HZ + 1);
    // One frame per step, numbered without gaps.
    expect(frames.size).toBe(sends.length);
    expect([...frames.keys()].every((seq, i) => seq === i)).toBe(true);
    // Far below the server's 4 KB payload limit, even as JSON.
    expect(largest).toBeLessThan(400);
  });

  it('a 30 fps display still produces a frame for every input step', () => {
    const { sends, frames } = run(30, 10, sweeping);
    expect(sends.length / 10).toBeCloseTo(30, 0);
    expect(frames.size / 10).toBeGreaterThan(INPUT_HZ - 0.2);
  });

  it('sends an unchanged input every step too: the server plays steps, not changes', () => {
    const hold = inputFrame({ aimX: 1 });
    const { sends } = run(144, 10, () => hold);
    expect(sends.length / 10).toBeGreaterThan(INPUT_HZ - 0.2);
  });

  it("carries the newest three frames, oldest first, the newest being this step's input", () => {
    const pacer = new InputPacer();
    expect(pacer.offer(0, sweeping(0))?.frames.map((f) => f.seq)).toEqual([0]);
    // Four more frames of a 240 Hz display in the same 25 ms step: held back.
    for (let f = 1; f <= 4; f++) expect(pacer.offer((f * 1000) / 240, sweeping(f))).toBeNull();
    expect(pacer.offer(25, sweeping(6))?.frames.map((f) => f.seq)).toEqual([0, 1]);
    const third = pacer.offer(50, sweeping(12));
    const fourth = pacer.offer(75, sweeping(18));
    expect(third?.frames.map((f) => f.seq)).toEqual([0, 1, 2]);
    expect(fourth?.frames.map((f) => f.seq)).toEqual([1, 2, 3]);
    expect(fourth?.frames[2]).toEqual({ ...sweeping(18), seq: 3 });
  });

  it('stamps each frame with the server tick its screen showed, when known', () => {
    const pacer = new InputPacer();
    expect(pacer.offer(0, sweeping(0))?.frames[0]?.viewTick).toBeUndefined();
    expect(pacer.offer(25, sweeping(1), 1234.56)?.frames[1]?.viewTick).toBe(1234.6);
  });

  it('after a reset (reconnection) sends at once and keeps counting', () => {
    const pacer = new InputPacer();
    const hold = sweeping(0);
    pacer.offer(0, hold);
    expect(pacer.offer(10, hold)).toBeNull();
    pacer.reset();
    expect(pacer.offer(11, hold)?.frames).toEqual([{ ...hold, seq: 1 }]);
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
