import { FAIR_VIEW_AREA } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { FollowCamera, fairView, screenToWorld, worldToScreen } from './camera.js';

describe('fair view', () => {
  it('shows the same world area on every aspect ratio within 1:3…3:1', () => {
    for (const [w, h] of [
      [390, 844],
      [1920, 1080],
      [2560, 1080],
      [1024, 1024],
    ] as const) {
      const view = fairView(w, h);
      expect(view.width * view.height).toBeCloseTo(FAIR_VIEW_AREA, 0);
      expect(view.width / view.height).toBeCloseTo(w / h, 5);
    }
  });

  it('round-trips world and screen coordinates with y up in the world', () => {
    const view = { x: 100, y: -50, ...fairView(800, 600) };
    const p = worldToScreen(view, 800, 600, 300, 200);
    expect(p.y).toBeLessThan(300);
    const back = screenToWorld(view, 800, 600, p.x, p.y);
    expect(back.x).toBeCloseTo(300, 6);
    expect(back.y).toBeCloseTo(200, 6);
  });

  it('follows the target smoothly and jumps only for long distances', () => {
    const camera = new FollowCamera(60, 3000);
    camera.update(0, 0, 16);
    camera.update(100, 0, 16);
    expect(camera.x).toBeGreaterThan(0);
    expect(camera.x).toBeLessThan(100);
    camera.update(10_000, 0, 16);
    expect(camera.x).toBe(10_000);
  });
});
