import { describe, expect, it } from 'vitest';
import { framePoint, safeFrame } from './safe-frame.js';

describe('safe frame', () => {
  it('moves each edge past the controls on it: score bar and ⚙ (top), "Scores" (right), minimap (bottom)', () => {
    // A 390 × 844 phone: score bar at the top centre, ⚙ and "Scores" top right, minimap bottom left.
    const scoreBar = { left: 60, top: 8, right: 330, bottom: 30 };
    const gear = { left: 340, top: 6, right: 384, bottom: 50 };
    const scores = { left: 340, top: 56, right: 384, bottom: 100 };
    const minimap = { left: 8, top: 740, right: 104, bottom: 836 };
    const frame = safeFrame(390, 844, [scoreBar, gear, scores, minimap], 28);
    // ⚙ touches the top and the right edge alike (top wins a tie); "Scores" is nearer the right.
    expect(frame).toEqual({ left: 28, top: 50 + 14, right: 340 - 14, bottom: 740 - 14 });
    // Straight up, an arrow sits on the frame's top; toward the upper right corner, inside it.
    const up = framePoint(Math.PI / 2, 390, 844, frame);
    expect(up.x).toBeCloseTo(195);
    expect(up.y).toBeCloseTo(64);
    const corner = framePoint(Math.PI / 4, 390, 844, frame);
    expect(corner.x).toBeLessThanOrEqual(frame.right + 1e-9);
    expect(corner.y).toBeGreaterThanOrEqual(frame.top - 1e-9);
  });

  it('ignores controls in the middle and never shrinks the frame to nothing', () => {
    const frame = safeFrame(360, 640, [{ left: 150, top: 300, right: 210, bottom: 340 }], 28);
    expect(frame).toEqual({ left: 28, top: 28, right: 332, bottom: 612 });
    const huge = safeFrame(360, 640, [{ left: 0, top: 0, right: 360, bottom: 400 }], 28);
    expect(huge.top).toBe(640 * 0.375);
  });
});
