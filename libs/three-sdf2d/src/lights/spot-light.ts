import { Color, type ColorRepresentation, Vector2 } from 'three';
import { defineLight, Light, type LightDescriptor } from './descriptor.js';
import { falloffOrRange } from './reach.js';

/** Descriptor of {@link SpotLight}: sdf-2d's falloff inside a cone with a soft edge. */
export const spotLightDescriptor: LightDescriptor = defineLight<SpotLight>({
  name: 'spotLight',
  properties: {
    center: 'position',
    direction: 'vector',
    color: 'color',
    intensity: 'float',
    angle: 'float',
    penumbra: 'float',
  },
  glsl: `vec3 light(vec2 p, vec2 center, vec2 direction, vec3 color, float intensity, float angle, float penumbra) {
  vec2 toPoint = p - center;
  float d = length(toPoint);
  float f = d / max(intensity, 1e-6) + 1.0;
  float c = dot(normalize(direction), toPoint / max(d, 1e-6));
  float outer = cos(angle);
  float inner = cos(angle * (1.0 - clamp(penumbra, 0.0, 1.0)));
  return color / (f * f) * smoothstep(outer, max(inner, outer + 1e-4), c);
}`,
  reach: (light, out) => {
    falloffOrRange(light, out);
    out.cone(light.center, light.direction, light.angle, out.radius, out.window);
  },
});

/**
 * A cone light: sdf-2d's falloff inside `angle` (half angle, radians) around `direction`, with a
 * soft edge over the outer `penumbra` share of the angle (three.js's SpotLight parameters). The
 * general form of {@link Flashlight}, which keeps sdf-2d's fixed cone.
 *
 * @example
 * ```ts
 * const spot = new SpotLight(new Vector2(0, 0), 0xffeecc, 300, new Vector2(1, 0), Math.PI / 6, 0.3);
 * spot.range = 400;
 * ```
 * @see the Lights guide of the docs
 */
export class SpotLight extends Light {
  readonly descriptor = spotLightDescriptor;
  constructor(
    center = new Vector2(),
    color: ColorRepresentation = 0xffffff,
    intensity = 1,
    /** Pointing direction (any length). */
    public direction = new Vector2(1, 0),
    /** Half angle of the cone in radians (< π). */
    public angle = Math.PI / 6,
    /** Share of the angle over which the edge softens, 0 (hard) – 1. */
    public penumbra = 0.2,
  ) {
    super(center, new Color(color), intensity);
  }
}
