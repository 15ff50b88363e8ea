import { Color, type ColorRepresentation, Vector2 } from 'three';
import { defineLight, Light, type LightDescriptor } from './descriptor.js';
import { falloffOrRange } from './reach.js';

/** Descriptor of {@link LineLight}: sdf-2d's falloff by distance to a segment. */
export const lineLightDescriptor: LightDescriptor = defineLight<LineLight>({
  name: 'lineLight',
  properties: {
    center: 'position',
    to: 'position',
    color: 'color',
    intensity: 'float',
    radius: 'float',
    range: 'float',
  },
  // The window by distance from the tube matches the reach capsule, so culling shows no seam; the
  // reach and the window are the shared ones (falloffReach, reachWindow in light-sums-glsl.ts).
  glsl: `vec2 lightNearest(vec2 p, vec2 a, vec2 b) {
  vec2 e = b - a;
  return a + e * clamp(dot(p - a, e) / max(dot(e, e), 1e-6), 0.0, 1.0);
}
vec3 light(vec2 p, vec2 center, vec2 to, vec3 color, float intensity, float radius, float range) {
  float d = max(distance(p, lightNearest(p, center, to)) - radius, 0.0);
  float f = d / max(intensity, 1e-6) + 1.0;
  float reach = falloffReach(color, intensity);
  bool ranged = range > 0.0 && range < reach;
  return color / (f * f) * reachWindow(d, ranged ? range : reach, ranged ? 2 : 1);
}`,
  shadowTarget: `vec2 lightShadowTarget(vec2 p, vec2 center, vec2 to, vec3 color, float intensity, float radius, float range) {
  return lightNearest(p, center, to);
}`,
  // Half the segment's extent across the ray (plus the tube), over the distance: the tangent of
  // the half angle it spans from p.
  shadowSpread: `float lightShadowSpread(vec2 p, vec2 center, vec2 to, vec3 color, float intensity, float radius, float range) {
  vec2 e = to - center;
  vec2 r = lightNearest(p, center, to) - p;
  float dist = max(length(r), 1e-3);
  float across = abs(e.x * r.y - e.y * r.x) / dist;
  return (0.5 * across + radius) / dist + 0.02;
}`,
  reach: (light, out) => {
    // The range when set and nearer than the falloff reach (as every ranged light), from the tube.
    falloffOrRange(light, out);
    const reach = out.radius;
    out.capsule(light.center, light.to, reach > 0 ? reach + light.radius : 0);
  },
});

/**
 * A glowing segment from `center` to `to` (a tube of `radius`): neon signs, lasers. Radiance is
 * sdf-2d's falloff by distance to the tube; shadows have a penumbra as wide as the tube looks from
 * each point, so an occluder must hide all of it to shadow fully.
 * A set `range` ends the light smoothly at that distance from the tube. Not culled by its centre:
 * `lightCutoffDistance` measures from the whole segment.
 *
 * @example
 * ```ts
 * sdf.add(new LineLight(new Vector2(-100, 0), new Vector2(100, 0), 0xff3366, 40, 2));
 * ```
 * @see the Lights guide of the docs
 */
export class LineLight extends Light {
  readonly descriptor = lineLightDescriptor;
  constructor(
    from = new Vector2(),
    /** Second end of the segment, world units. */
    public to = new Vector2(100, 0),
    color: ColorRepresentation = 0xffffff,
    intensity = 20,
    /** Tube radius: radiance is full within it. */
    public radius = 0,
  ) {
    super(from, new Color(color), intensity);
  }
}
