import { Color, type ColorRepresentation, Vector2 } from 'three';
import { defineLight, Light, type LightDescriptor } from './descriptor.js';

/** Descriptor of {@link DirectionalLight}: constant radiance, shadows traced against the direction. */
export const directionalLightDescriptor: LightDescriptor = defineLight<DirectionalLight>({
  name: 'directionalLight',
  properties: {
    center: 'position',
    direction: 'vector',
    color: 'color',
    intensity: 'float',
    shadowDistance: 'float',
  },
  glsl: `vec3 light(vec2 p, vec2 center, vec2 direction, vec3 color, float intensity, float shadowDistance) {
  return color * intensity;
}`,
  shadowTarget: `vec2 lightShadowTarget(vec2 p, vec2 center, vec2 direction, vec3 color, float intensity, float shadowDistance) {
  return p - normalize(direction) * shadowDistance;
}`,
  reach: (_light, out) => {
    out.everywhere(false);
  },
});

/**
 * Parallel light over the whole view (sun, moon): radiance `color × intensity` everywhere, light
 * travelling along `direction`. Shadows are traced toward the light for `shadowDistance` world
 * units, so occluders farther than that cast none and shadows soften with length. `center` is
 * unused; the light is never culled by `lightCutoffDistance`.
 *
 * @example
 * ```ts
 * sdf.add(new DirectionalLight(new Vector2(1, -1), 0xfff2dd, 0.6, 300));
 * ```
 * @see the Lights guide of the docs
 */
export class DirectionalLight extends Light {
  readonly descriptor = directionalLightDescriptor;
  constructor(
    /** Direction the light travels (any length): (1, −1) comes from the top left. */
    public direction = new Vector2(1, -1),
    color: ColorRepresentation = 0xffffff,
    intensity = 0.5,
    /** How far shadows are traced, world units. */
    public shadowDistance = 300,
  ) {
    super(new Vector2(), new Color(color), intensity);
  }
}
