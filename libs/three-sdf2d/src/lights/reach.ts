import type { Color, Vector2 } from 'three';

/**
 * How a light's radiance is cut to zero at its reach (by distance from its centre).
 * - `None`: no window (the light's GLSL ends it itself, or it is unbounded).
 * - `Falloff`: 1 − smoothstep(0.8 R, R, d); the tail it removes is below one 8-bit step.
 * - `Range`: (1 − (d / R)⁴)², three.js's PointLight window, for an explicit `range`.
 */
export const ReachWindow = { None: 0, Falloff: 1, Range: 2 } as const;
export type ReachWindow = (typeof ReachWindow)[keyof typeof ReachWindow];

/**
 * Linear level below which a light is invisible on 8-bit output: half a step of sRGB at black
 * (0.5 / 255 / 12.92, the steepest part of the curve), so it also holds for linear output.
 */
export const INVISIBLE_LEVEL = 0.5 / 255 / 12.92;

/**
 * The region a light can brighten (world units), filled by a light type's `reach` function and
 * reused for every light of a frame (no allocation). Kinds: `none` (reaches nothing), `circle`,
 * `cone` (a circular sector), `capsule` (every point within `radius` of a segment), `everywhere`.
 */
export class LightReach {
  kind: 'none' | 'circle' | 'cone' | 'capsule' | 'everywhere' = 'everywhere';
  x = 0;
  y = 0;
  /** Segment end (capsule). */
  x2 = 0;
  y2 = 0;
  radius = Number.POSITIVE_INFINITY;
  /** Unit axis and half angle (radians) of a cone. */
  dx = 1;
  dy = 0;
  halfAngle = Math.PI;
  window: ReachWindow = ReachWindow.None;
  /**
   * The light is somewhere: `lightCutoffDistance` culls it when its centre is far from the view.
   * `false` for lights that come from everywhere (directional, ambient).
   */
  anchored = true;

  /** Everywhere within `radius` of `center`, windowed by distance from it. */
  circle(center: Vector2, radius: number, window: ReachWindow = ReachWindow.None): this {
    this.kind = radius > 0 ? 'circle' : 'none';
    this.anchored = true;
    this.x = center.x;
    this.y = center.y;
    this.radius = radius;
    this.window = window;
    return this;
  }

  /** Points within `radius` of `center` and `halfAngle` of `direction` (any length). */
  cone(
    center: Vector2,
    direction: Vector2,
    halfAngle: number,
    radius: number,
    window: ReachWindow = ReachWindow.None,
  ): this {
    if (halfAngle >= Math.PI) return this.circle(center, radius, window);
    this.circle(center, radius, window);
    if (this.kind === 'none') return this;
    const length = Math.hypot(direction.x, direction.y);
    if (!(length > 0) || halfAngle <= 0) {
      this.kind = 'none';
      return this;
    }
    this.kind = 'cone';
    this.dx = direction.x / length;
    this.dy = direction.y / length;
    this.halfAngle = halfAngle;
    return this;
  }

  /** Points within `radius` of segment `from`–`to` (no centre window). */
  capsule(from: Vector2, to: Vector2, radius: number): this {
    this.kind = radius > 0 ? 'capsule' : 'none';
    this.anchored = true;
    this.x = from.x;
    this.y = from.y;
    this.x2 = to.x;
    this.y2 = to.y;
    this.radius = radius;
    this.window = ReachWindow.None;
    return this;
  }

  /** Every point; `anchored: false` also exempts it from `lightCutoffDistance`. */
  everywhere(anchored = true): this {
    this.kind = 'everywhere';
    this.anchored = anchored;
    this.radius = Number.POSITIVE_INFINITY;
    this.window = ReachWindow.None;
    return this;
  }

  nothing(): this {
    this.kind = 'none';
    return this;
  }
}

/** The default reach of a light type that gives none: everywhere. */
export function unboundedReach(_light: unknown, out: LightReach): void {
  out.everywhere();
}

/**
 * Distance at which sdf-2d's falloff `color / (d / intensity + 1)²` drops below
 * {@link INVISIBLE_LEVEL} in its brightest channel (0 when it never rises above it).
 */
export function falloffReach(color: Color, intensity: number, fade = 1): number {
  const peak = Math.max(color.r, color.g, color.b) * fade;
  if (!(peak > INVISIBLE_LEVEL) || !(intensity > 0)) return 0;
  return intensity * (Math.sqrt(peak / INVISIBLE_LEVEL) - 1);
}

/**
 * Sets `out.radius` and `out.window` for a light with sdf-2d's falloff: its `range` when set and
 * nearer than the falloff reach, else the falloff reach.
 */
export function falloffOrRange(
  light: { color: Color; intensity: number; range: number },
  out: LightReach,
): void {
  const auto = falloffReach(light.color, light.intensity);
  const ranged = light.range > 0 && light.range < auto;
  out.radius = ranged ? light.range : auto;
  out.window = ranged ? ReachWindow.Range : ReachWindow.Falloff;
}
