import { expect, test } from 'vitest';
import { FrameClock, type FrameSink } from '../../src/layer/frame-clock.js';

function recorder() {
  const calls: string[] = [];
  const sink: FrameSink = {
    addFrame: (ms) => calls.push(`frame ${ms}`),
    discardWindow: () => calls.push('discard'),
  };
  return { calls, sink };
}

test('continuous frames feed the sink and the smoothed fps', () => {
  const { calls, sink } = recorder();
  const clock = new FrameClock(sink);
  for (let i = 0; i < 30; i++) clock.tick(i * 20, true);
  expect(calls[0]).toBe('discard'); // no previous frame to measure against
  expect(calls.slice(1)).toEqual(Array.from({ length: 29 }, () => 'frame 20'));
  expect(clock.fps).toBeCloseTo(50, 6);
});

test('on-demand frames and stalls drop the window instead of reporting a low frame rate', () => {
  const { calls, sink } = recorder();
  const clock = new FrameClock(sink);
  clock.tick(0, true);
  clock.tick(16, true);
  clock.tick(5000, true); // a hidden tab
  clock.tick(5016, false); // frameloop="demand"
  expect(calls).toEqual(['discard', 'frame 16', 'discard', 'discard']);
  expect(clock.fps).toBeCloseTo(62.5, 6);
});
