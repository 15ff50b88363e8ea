import { PROJECTILE_SPEED } from '../rules/constants.js';

/** A point or a velocity in world units (per second for velocities). */
export interface Vec {
  readonly x: number;
  readonly y: number;
}

/**
 * Unit aim from `from` that meets a target at `target` moving at constant `velocity` (units/s),
 * for a shot flying at {@link PROJECTILE_SPEED}: the flight time is refined a few times, which
 * converges for any target slower than the projectile. Gravity and bounces are ignored, so it is
 * the lead a player would take by eye. A target on `from` gives the aim (1, 0).
 */
export function leadAim(from: Vec, target: Vec, velocity: Vec): Vec {
  let flight = Math.hypot(target.x - from.x, target.y - from.y) / PROJECTILE_SPEED;
  for (let k = 0; k < 3; k++)
    flight =
      Math.hypot(target.x + velocity.x * flight - from.x, target.y + velocity.y * flight - from.y) /
      PROJECTILE_SPEED;
  const ax = target.x + velocity.x * flight - from.x;
  const ay = target.y + velocity.y * flight - from.y;
  const len = Math.hypot(ax, ay);
  return len === 0 ? { x: 1, y: 0 } : { x: ax / len, y: ay / len };
}
