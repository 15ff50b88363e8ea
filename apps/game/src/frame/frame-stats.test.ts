import { describe, expect, it } from 'vitest';
import { FRAME_TIMES_KEPT, FrameStats } from './frame-stats.js';

describe('FrameStats', () => {
  it('keeps the last frame intervals oldest first, and the last frame work and cascades', () => {
    const stats = new FrameStats();
    for (let i = 0; i < FRAME_TIMES_KEPT + 5; i++) stats.recordFrame(i, i / 10, i % 4);
    const view = stats.view();
    expect(view.frames).toBe(FRAME_TIMES_KEPT + 5);
    expect(view.frameTimes).toHaveLength(FRAME_TIMES_KEPT);
    expect(view.frameTimes[0]).toBe(5);
    expect(view.frameTimes.at(-1)).toBe(FRAME_TIMES_KEPT + 4);
    expect(view.lastFrameMs).toBeCloseTo((FRAME_TIMES_KEPT + 4) / 10);
    expect(view.giCascades).toBe((FRAME_TIMES_KEPT + 4) % 4);
  });

  it('counts only the own shots and hits, and reports sent', () => {
    const stats = new FrameStats();
    stats.countEvents(
      [
        { type: 'shot', shooterId: 'me' },
        { type: 'shot', shooterId: 'you' },
        { type: 'hit', shooterId: 'you', targetId: 'me' },
        { type: 'hit', shooterId: 'me', targetId: 'you' },
        { type: 'hit', shooterId: 'me', targetId: 'them' },
      ] as never,
      'me',
    );
    stats.reportSent();
    const view = stats.view();
    expect([view.shotsFired, view.hitsTaken, view.hitsLanded, view.statsSent]).toEqual([1, 1, 2, 1]);
    expect(view.frames).toBe(0);
    expect(view.frameTimes).toEqual([]);
  });

  it('hands out copies: a reader cannot change the statistics', () => {
    const stats = new FrameStats();
    stats.recordFrame(16, 1, 0);
    (stats.view().frameTimes as number[]).length = 0;
    expect(stats.view().frameTimes).toEqual([16]);
  });
});
