import { fairViewSize } from '@decla-red/game-core';
import type { ViewRect } from './frame.js';

/**
 * World size of the view for a canvas of `width`×`height` pixels: game-core's fair view (area
 * fixed, shape following the canvas within 1:3…3:1), the same the server bounds every view by.
 */
export function fairView(width: number, height: number): { width: number; height: number } {
  return fairViewSize(width / Math.max(1, height));
}

/** Pixels per world unit for a canvas showing `view` (the view covers the canvas). */
export function pixelsPerUnit(view: ViewRect, canvasWidth: number, canvasHeight: number): number {
  // When the aspect is clamped the view is letterboxed into the larger scale, cropping the edges.
  return Math.max(canvasWidth / view.width, canvasHeight / view.height);
}

/** World point → CSS pixels (origin top-left, y down). */
export function worldToScreen(
  view: ViewRect,
  canvasWidth: number,
  canvasHeight: number,
  x: number,
  y: number,
): { x: number; y: number } {
  const k = pixelsPerUnit(view, canvasWidth, canvasHeight);
  return { x: canvasWidth / 2 + (x - view.x) * k, y: canvasHeight / 2 - (y - view.y) * k };
}

/** CSS pixels → world point. */
export function screenToWorld(
  view: ViewRect,
  canvasWidth: number,
  canvasHeight: number,
  px: number,
  py: number,
): { x: number; y: number } {
  const k = pixelsPerUnit(view, canvasWidth, canvasHeight);
  return { x: view.x + (px - canvasWidth / 2) / k, y: view.y - (py - canvasHeight / 2) / k };
}

/**
 * Camera that follows a target with a short exponential lag (the predicted pose is already smooth;
 * the lag hides respawn jumps by gliding there instead — beyond `snap` units it jumps).
 */
export class FollowCamera {
  x = 0;
  y = 0;
  private placed = false;

  constructor(
    private readonly timeConstantMs = 60,
    private readonly snap = 3000,
  ) {}

  update(targetX: number, targetY: number, dtMs: number): void {
    if (!this.placed || Math.hypot(targetX - this.x, targetY - this.y) > this.snap) {
      this.x = targetX;
      this.y = targetY;
      this.placed = true;
      return;
    }
    const f = 1 - Math.exp(-Math.max(0, dtMs) / this.timeConstantMs);
    this.x += (targetX - this.x) * f;
    this.y += (targetY - this.y) * f;
  }
}
