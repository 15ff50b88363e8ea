import { describe, expect, it } from 'vitest';
import { PROJECTILE_SPEED } from '../src/rules/constants.js';
import { leadAim } from '../src/sim/aim.js';

describe('leadAim', () => {
  it('aims straight at a still target', () => {
    expect(leadAim({ x: 0, y: 0 }, { x: 0, y: 300 }, { x: 0, y: 0 })).toEqual({ x: 0, y: 1 });
  });

  it('leads a crossing target so the shot meets it', () => {
    const from = { x: 0, y: 0 };
    const target = { x: 600, y: 0 };
    const v = { x: 0, y: PROJECTILE_SPEED / 4 };
    const aim = leadAim(from, target, v);
    expect(aim.y).toBeGreaterThan(0);
    expect(Math.hypot(aim.x, aim.y)).toBeCloseTo(1, 9);
    // Where the projectile and the target are when the shot has flown as far as the target's path.
    const t = target.x / (aim.x * PROJECTILE_SPEED);
    expect(Math.abs(aim.y * PROJECTILE_SPEED * t - v.y * t)).toBeLessThan(1);
  });

  it('gives a unit aim for a target on the shooter', () => {
    expect(leadAim({ x: 5, y: 5 }, { x: 5, y: 5 }, { x: 0, y: 0 })).toEqual({ x: 1, y: 0 });
  });
});
