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

  it('feeds every real frame time to the listener, slow ones too, and discards hidden-tab gaps', () => {
    const s = fakeScheduler();
    const log: string[] = [];
    const listener: FrameTimeListener = {
      addFrame: (ms) => log.push(`frame ${ms}`),
      discardWindow: () => log.push('discard'),
    };
    const doc = fakeVisibility();
    const frames: AnimationFrame[] = [];
    runAnimation((f) => void frames.push(f), { ...s, frameListener: listener, visibility: doc });
    s.step(20);
    s.step(25);
    s.step(400); // a slow frame: clamped for the animation, but real for the statistics
    doc.set(true);
    doc.set(false);
    s.step(5000); // the tab was hidden meanwhile
    s.step(20);
    expect(log).toEqual(['frame 25', 'frame 400', 'discard', 'frame 20']);
    expect(frames.map((f) => f.wasHidden)).toEqual([false, false, false, true, false]);
    expect(frames.map((f) => f.resumed)).toEqual([false, false, true, true, false]);
  });

  it('continues after a hidden tab with the previous frame delta, not a jump', () => {
    const s = fakeScheduler();
    const doc = fakeVisibility();
    const frames: AnimationFrame[] = [];
    runAnimation((f) => void frames.push(f), { ...s, visibility: doc });
    s.step(16);
    s.step(16);
    doc.set(true);
    doc.set(false);
    s.step(60_000);
    s.step(16);
    expect(frames[2]?.wasHidden).toBe(true);
    expect(frames[2]?.delta).toBeCloseTo(0.016, 6);
    expect(frames[3]?.time).toBeCloseTo(3 * 0.016, 6); // the first tick has delta 0
  });

  it('stops listening for visibility changes when stopped', () => {
    const s = fakeScheduler();
    const doc = fakeVisibility();
    const loop = runAnimation(() => true, { ...s, visibility: doc });
    expect(doc.listeners).toBe(1);
    loop.stop();
    expect(doc.listeners).toBe(0);
  });
});

function fakeVisibility() {
  const listeners = new Set<() => void>();
  const doc = {
    hidden: false,
    addEventListener: (_: 'visibilitychange', l: () => void) => void listeners.add(l),
    removeEventListener: (_: 'visibilitychange', l: () => void) => void listeners.delete(l),
    set(hidden: boolean) {
      doc.hidden = hidden;
      for (const l of listeners) l();
    },
    get listeners() {
      return listeners.size;
    },
  };
  return doc;
}
