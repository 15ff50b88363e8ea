import { Color, type ColorRepresentation, Vector2 } from 'three';
import { defineLight, Light, type LightDescriptor } from './descriptor.js';
import { falloffOrRange } from './reach.js';

/** Descriptor of {@link CircleLight}: colour / (d / intensity + 1)². */
export const circleLightDescriptor: LightDescriptor = defineLight<CircleLight>({
  name: 'circleLight',
  properties: { center: 'position', color: 'color', intensity: 'float' },
  glsl: `vec3 light(vec2 p, vec2 center, vec3 color, float intensity) {
  float f = distance(p, center) / max(intensity, 1e-6) + 1.0;
  return color / (f * f);
}`,
  reach: (light, out) => {
    falloffOrRange(light, out);
    out.circle(light.center, out.radius, out.window);
  },
});

/** An omnidirectional point light with inverse-square-like falloff (sdf-2d's CircleLight). */
export class CircleLight extends Light {
  readonly descriptor = circleLightDescriptor;
  constructor(center = new Vector2(), color: ColorRepresentation = 0xffffff, intensity = 1) {
    super(center, new Color(color), intensity);
  }
}

/** Descriptor of {@link Flashlight}: a {@link CircleLight} masked by a cone around `direction`. */
/** Half angle where sdf-2d's flashlight cone reaches zero: dot(direction, ray) = 0.9. */
const FLASHLIGHT_HALF_ANGLE = Math.acos(0.9);

export const flashlightDescriptor: LightDescriptor = defineLight<Flashlight>({
  name: 'flashlight',
  properties: {
    center: 'position',
    direction: 'vector',
    color: 'color',
    intensity: 'float',
    startCutoff: 'float',
  },
  glsl: `vec3 light(vec2 p, vec2 center, vec2 direction, vec3 color, float intensity, float startCutoff) {
  vec2 toLight = center - p;
  float d = length(toLight);
  float f = d / max(intensity, 1e-6) + 1.0;
  float cone = smoothstep(0.0, 1.0, 10.0 * max(0.0, dot(normalize(direction), -toLight / max(d, 1e-6)) - 0.9));
  return color / (f * f) * cone * smoothstep(0.0, 1.0, d / max(startCutoff, 1e-6));
}`,
  reach: (light, out) => {
    falloffOrRange(light, out);
    out.cone(light.center, light.direction, FLASHLIGHT_HALF_ANGLE, out.radius, out.window);
  },
});

/** A cone light pointing along `direction` (sdf-2d's Flashlight); dark closer than `startCutoff`. */
export class Flashlight extends Light {
  readonly descriptor = flashlightDescriptor;
  constructor(
    center = new Vector2(),
    color: ColorRepresentation = 0xffffff,
    intensity = 1,
    /** Pointing direction (any length). */
    public direction = new Vector2(1, 0),
    /** Distance from the centre over which the cone fades in, in world units. */
    public startCutoff = 0,
  ) {
    super(center, new Color(color), intensity);
  }
}
