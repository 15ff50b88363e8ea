import type { TouchJoystick } from '../controls/joystick.js';
import { pixelsPerUnit, worldToScreen } from '../frame/camera.js';
import type { FrameState } from '../frame/frame.js';

/**
 * 2D overlay over the SDF canvas: eyes on every head (an SDF union would hide them inside the
 * head) and the touch joystick. Cheap: a few arcs per character.
 */
export function drawOverlay(
  ctx: CanvasRenderingContext2D,
  frame: FrameState,
  width: number,
  height: number,
  joystick: TouchJoystick,
): void {
  ctx.clearRect(0, 0, width, height);
  const k = pixelsPerUnit(frame.view, width, height);
  for (const c of frame.characters) {
    const head = c.circles[0];
    const p = worldToScreen(frame.view, width, height, head.x, head.y);
    const r = head.r * k;
    if (p.x < -r || p.y < -r || p.x > width + r || p.y > height + r) continue;
    // Eyes sit across the head's "right" axis and shift toward where the character looks.
    const rx = Math.cos(c.angle);
    const ry = -Math.sin(c.angle);
    const look = Math.hypot(c.lookX, c.lookY) || 1;
    const lx = (c.lookX / look) * r * 0.25;
    const ly = (-c.lookY / look) * r * 0.25;
    for (const side of [-1, 1]) {
      const ex = p.x + rx * side * r * 0.35 + lx;
      const ey = p.y + ry * side * r * 0.35 + ly;
      ctx.fillStyle = 'rgba(255,255,255,0.95)';
      ctx.beginPath();
      ctx.arc(ex, ey, r * 0.22, 0, Math.PI * 2);
      ctx.fill();
      ctx.fillStyle = '#1b1424';
      ctx.beginPath();
      ctx.arc(ex + lx * 0.4, ey + ly * 0.4, r * 0.11, 0, Math.PI * 2);
      ctx.fill();
    }
  }
  const knob = joystick.knob;
  if (knob) {
    ctx.strokeStyle = 'rgba(255,255,255,0.5)';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(knob.originX, knob.originY, 60, 0, Math.PI * 2);
    ctx.stroke();
    ctx.fillStyle = 'rgba(255,255,255,0.6)';
    ctx.beginPath();
    ctx.arc(knob.x, knob.y, 22, 0, Math.PI * 2);
    ctx.fill();
  }
}
