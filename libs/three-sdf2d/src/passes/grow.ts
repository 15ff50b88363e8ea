import type { Vector2, WebGLRenderTarget } from 'three';

/**
 * Grows `target` to hold `width × height` (it never shrinks, so changing a resolution scale every
 * frame reallocates nothing) and makes that part its viewport; `used` receives the size in use.
 */
export function growTo(target: WebGLRenderTarget, used: Vector2, width: number, height: number): void {
  const w = Math.max(1, Math.round(width));
  const h = Math.max(1, Math.round(height));
  if (w > target.width || h > target.height)
    target.setSize(Math.max(w, target.width), Math.max(h, target.height));
  used.set(w, h);
  target.viewport.set(0, 0, w, h);
  target.scissor.set(0, 0, w, h);
}
