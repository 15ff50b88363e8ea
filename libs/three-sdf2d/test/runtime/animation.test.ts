import { describe, expect, it } from 'vitest';
import { type AnimationFrame, type FrameTimeListener, runAnimation } from '../../src/runtime/animation.js';

/** A hand-driven requestAnimationFrame and clock. */
function fakeScheduler() {
  let nowMs = 1000;
  let nextId = 1;
  const pending = new Map<number, (t: number) => void>();
  return {
    requestFrame: (cb: (t: number) => void) => {
      const id = nextId++;
      pending.set(id, cb);
      return id;
    },
    cancelFrame: (id: number) => {
      pending.delete(id);
    },
    now: () => nowMs,
    /** Advances the clock by `ms` and runs the callbacks that were scheduled. */
    step(ms: number) {
      nowMs += ms;
      const callbacks = [...pending.values()];
      pending.clear();
      for (const cb of callbacks) cb(nowMs);
    },
    get pendingCount() {
      return pending.size;
    },
  };
}

describe('runAnimation', () => {
  it('passes accumulated time and delta in seconds', () => {
    const s = fakeScheduler();
    const frames: AnimationFrame[] = [];
    runAnimation((f) => void frames.push(f), s);
    for (let i = 0; i < 4; i++) s.step(16);
    expect(frames.map((f) => f.frame)).toEqual([0, 1, 2, 3]);
    expect(frames[0]?.delta).toBe(0);
    expect(frames[1]?.delta).toBeCloseTo(0.016, 6);
    expect(frames[3]?.time).toBeCloseTo(0.048, 6);
  });

  it('clamps the delta after a long gap so time does not jump', () => {
    const s = fakeScheduler();
    const frames: AnimationFrame[] = [];
    runAnimation((f) => void frames.push(f), { ...s, maxDelta: 0.05 });
    s.step(16);
    s.step(16);
    s.step(30_000); // tab hidden for half a minute
    s.step(16);
    const resumed = frames[2];
    expect(resumed?.resumed).toBe(true);
    expect(resumed?.delta).toBe(0.05);
    expect(resumed?.rawDelta).toBeCloseTo(30, 6);
    expect(frames[3]?.time).toBeCloseTo(0.016 + 0.05 + 0.016, 6);
  });

  it('stops when the callback returns false and resolves finished', async () => {
    const s = fakeScheduler();
    let calls = 0;
    const loop = runAnimation(() => ++calls < 3, s);
    for (let i = 0; i < 10; i++) s.step(16);
    expect(calls).toBe(3);
    expect(loop.running).toBe(false);
    expect(s.pendingCount).toBe(0);
    await expect(loop.finished).resolves.toBeUndefined();
  });

  it('stop() cancels the scheduled frame', () => {
    const s = fakeScheduler();
    let calls = 0;
    const loop = runAnimation(() => void calls++, s);
    s.step(16);
    loop.stop();
    loop.stop();
    s.step(16);
    expect(calls).toBe(1);
    expect(s.pendingCount).toBe(0);
  });

  it('stops and rethrows when the callback throws', () => {
    const s = fakeScheduler();
    const loop = runAnimation(() => {
      throw new Error('boom');
    }, s);
    expect(() => s.step(16)).toThrow('boom');
    expect(loop.running).toBe(false);
    expect(s.pendingCount).toBe(0);
  });

  it('feeds real frame times to the listener and discards clamped gaps', () => {
    const s = fakeScheduler();
    const log: string[] = [];
    const listener: FrameTimeListener = {
      addFrame: (ms) => log.push(`frame ${ms}`),
      discardWindow: () => log.push('discard'),
    };
    runAnimation(() => true, { ...s, frameListener: listener });
    s.step(20);
    s.step(25);
    s.step(5000);
    s.step(20);
    expect(log).toEqual(['frame 25', 'discard', 'frame 20']);
  });
});
