import type { Color, Vector2 } from 'three';
import {
  glslIdentifier,
  layoutProperties,
  type PropertyLayout,
  type PropertySpec,
} from '../drawables/descriptor.js';
import { type LightReach, unboundedReach } from './reach.js';

/** Everything the renderer needs to shade with a user or built-in light type. */
export interface LightDescriptorInput<L extends Light = Light> {
  /** Unique GLSL-safe identifier, e.g. `'circleLight'`. */
  readonly name: string;
  /**
   * Property name → kind, passed to the GLSL in this order after `p`. Must contain
   * `center: 'position'`: shadows are traced from the pixel toward it.
   */
  readonly properties: Readonly<Record<string, PropertySpec>>;
  /**
   * GLSL defining `vec3 light(vec2 p, ...properties)`: the unshadowed radiance arriving at view-space
   * point `p` (world units). Helper identifiers starting with `light` are renamed per type.
   */
  readonly glsl: string;
  /**
   * Optional GLSL defining `vec2 lightShadowTarget(vec2 p, ...properties)`: the view-space point the
   * shadow ray from `p` is traced toward (the nearest point of an area light, or a point far away
   * against a direction for a parallel light). Default: `center`.
   */
  readonly shadowTarget?: string;
  /**
   * Optional GLSL defining `float lightShadowSpread(vec2 p, ...properties)`: for area lights, the
   * tangent of the light's angular half size seen from `p`. The shadow then has a penumbra of that
   * width around the ray (an occluder must hide the light's whole width to shadow fully) instead of
   * sdf-2d's point-light heuristic.
   */
  readonly shadowSpread?: string;
  /**
   * Where the light can reach, in world units, for culling and per-tile light lists: fills `out`
   * (see {@link LightReach}). Must contain every point the light brightens. Default: everywhere
   * (the light is evaluated on every tile of the view).
   */
  readonly reach?: (light: L, out: LightReach) => void;
}

/** A light type made by {@link defineLight}. */
export interface LightDescriptor {
  readonly kind: 'light';
  readonly name: string;
  readonly properties: Readonly<Record<string, PropertySpec>>;
  readonly glsl: string;
  readonly shadowTarget: string | null;
  readonly shadowSpread: string | null;
  /** vec4 texels per light; texel 0 is the renderer's header (type + fade / 2, height, reach, flags). */
  readonly slots: number;
  readonly layout: ReadonlyArray<PropertyLayout>;
  /** CPU reach (method syntax: a descriptor of a subclass is a descriptor of Light). */
  reach(light: Light, out: LightReach): void;
}

/**
 * Defines a light type from a GLSL radiance function.
 *
 * @example
 * ```ts
 * const disc = defineLight<DiscLight>({
 *   name: 'disc',
 *   properties: { center: 'position', color: 'color', radius: 'float' },
 *   glsl: 'vec3 light(vec2 p, vec2 c, vec3 color, float r) { return color * step(length(p - c), r); }',
 *   reach: (l, out) => out.circle(l.center, l.radius),
 * });
 * ```
 * @see the Lights guide of the docs
 */
export function defineLight<L extends Light = Light>(input: LightDescriptorInput<L>): LightDescriptor {
  if (!glslIdentifier.test(input.name))
    throw new Error(`three-sdf2d: light name "${input.name}" must be alphanumeric`);
  if (input.properties['center'] !== 'position') {
    throw new Error(`three-sdf2d: light "${input.name}" needs a property center: 'position'`);
  }
  if (!/\blight\s*\(/.test(input.glsl))
    throw new Error(`three-sdf2d: light "${input.name}" GLSL must define light(...)`);
  if (input.shadowTarget !== undefined && !/\blightShadowTarget\s*\(/.test(input.shadowTarget))
    throw new Error(`three-sdf2d: light "${input.name}" shadowTarget must define lightShadowTarget(...)`);
  if (input.shadowSpread !== undefined && !/\blightShadowSpread\s*\(/.test(input.shadowSpread))
    throw new Error(`three-sdf2d: light "${input.name}" shadowSpread must define lightShadowSpread(...)`);
  const { layout, floats } = layoutProperties(input.properties, true);
  const reach = input.reach as ((light: Light, out: LightReach) => void) | undefined;
  return {
    kind: 'light',
    name: input.name,
    properties: input.properties,
    glsl: input.glsl,
    shadowTarget: input.shadowTarget ?? null,
    shadowSpread: input.shadowSpread ?? null,
    slots: 1 + Math.ceil(floats / 4),
    layout,
    reach: reach ?? unboundedReach,
  };
}

/** Base class of every light. Fields are public and mutable. */
export abstract class Light {
  abstract readonly descriptor: LightDescriptor;
  /** Hidden lights are skipped. */
  visible = true;
  /** Trace soft shadows for this light; `false` costs no trace (light passes through objects). */
  castShadows = true;
  /**
   * Distance (world units) at which the light has faded to nothing, with a smooth window like
   * three.js's `PointLight.distance`. `0`: automatic, where the falloff drops below half an 8-bit
   * step. Smaller ranges mean shorter per-tile light lists. @defaultValue 0
   */
  range = 0;
  /**
   * Height above the ground plane, world units, for finite-height occluders: a shape of `height`
   * h shadows this light only where the ray from the pixel up to the light is still below h, so
   * its shadow ends. `0` (lights in the plane) keeps every shadow endless, as do shapes of the
   * default `Infinity` height. For a DirectionalLight, `height / shadowDistance` is the tangent of
   * the sun's elevation. Above 0 it also sets the light's elevation for relief shading (N·L;
   * 0 shades reliefs as if from 45°). @defaultValue 0
   */
  height = 0;
  constructor(
    /** World position; shadows are traced toward it. */
    public center: Vector2,
    /** Linear RGB colour. */
    public color: Color,
    /** Brightness; the falloff distance scales with it. */
    public intensity: number,
  ) {}
}
