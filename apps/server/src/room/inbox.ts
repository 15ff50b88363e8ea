import {
  clampViewArea,
  type Simulation,
  validateClientStats,
  validateInput,
  validateView,
} from '@decla-red/game-core';
import type { GameMetrics } from '../http/metrics.js';
import type { Session } from './session.js';

/** Client message types the room accepts. */
export type InboxType = 'input' | 'view' | 'clientStats';

/**
 * Validates one client message and applies it: input to the simulation, view size to the session
 * (bounded by the fair view), frame-rate reports to the metrics. Returns why it was refused, or
 * null when it was applied. Never throws.
 */
export function applyMessage(
  ctx: { sim: Simulation; metrics: GameMetrics },
  session: Session,
  type: InboxType,
  message: unknown,
): string | null {
  if (type === 'input') {
    const input = validateInput(message);
    if (!input.ok) return input.error;
    const { moveX, moveY, aimX, aimY, shoot } = input.value;
    ctx.sim.setInput(session.id, { move: { x: moveX, y: moveY }, aim: { x: aimX, y: aimY }, shoot });
    return null;
  }
  if (type === 'view') {
    const view = validateView(message);
    if (!view.ok) return view.error;
    // Bounded once here, so asking for a larger view than the fair one never widens the interest.
    const bounded = clampViewArea({ x: 0, y: 0, ...view.value });
    session.interest.width = bounded.width;
    session.interest.height = bounded.height;
    return null;
  }
  const stats = validateClientStats(message);
  if (!stats.ok) return stats.error;
  ctx.metrics.clientFps.observe(stats.value.fps);
  ctx.metrics.clientDistanceScale.observe(stats.value.distanceScale);
  ctx.metrics.clientLightsScale.observe(stats.value.lightsScale);
  return null;
}
