import type { Color, Vector2 } from 'three';
import {
  glslIdentifier,
  layoutProperties,
  type PropertyLayout,
  type PropertySpec,
} from '../drawables/descriptor.js';

/** Everything the renderer needs to shade with a user or built-in light type. */
export interface LightDescriptorInput {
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
  /** Maximum light count per frame (uniform array size). @defaultValue 32 */
  readonly maxCount?: number;
}

/** A light type made by {@link defineLight}. */
export interface LightDescriptor {
  readonly kind: 'light';
  readonly name: string;
  readonly properties: Readonly<Record<string, PropertySpec>>;
  readonly glsl: string;
  readonly maxCount: number;
  /** vec4 slots per light; slot 0 holds the renderer's fade factor. */
  readonly slots: number;
  readonly layout: ReadonlyArray<PropertyLayout>;
}

/**
 * Defines a light type from a GLSL radiance function.
 *
 * @example
 * ```ts
 * const spot = defineLight({
 *   name: 'spot',
 *   properties: { center: 'position', color: 'color', radius: 'float' },
 *   glsl: 'vec3 light(vec2 p, vec2 c, vec3 color, float r) { return color * step(length(p - c), r); }',
 * });
 * ```
 */
export function defineLight(input: LightDescriptorInput): LightDescriptor {
  if (!glslIdentifier.test(input.name))
    throw new Error(`three-sdf2d: light name "${input.name}" must be alphanumeric`);
  if (input.properties['center'] !== 'position') {
    throw new Error(`three-sdf2d: light "${input.name}" needs a property center: 'position'`);
  }
  if (!/\blight\s*\(/.test(input.glsl))
    throw new Error(`three-sdf2d: light "${input.name}" GLSL must define light(...)`);
  const { layout, floats } = layoutProperties(input.properties);
  return {
    kind: 'light',
    name: input.name,
    properties: input.properties,
    glsl: input.glsl,
    maxCount: input.maxCount ?? 32,
    slots: 1 + Math.ceil(floats / 4),
    layout,
  };
}

/** Base class of every light. Fields are public and mutable. */
export abstract class Light {
  abstract readonly descriptor: LightDescriptor;
  /** Hidden lights are skipped. */
  visible = true;
  constructor(
    /** World position; shadows are traced toward it. */
    public center: Vector2,
    /** Linear RGB colour. */
    public color: Color,
    /** Brightness; the falloff distance scales with it. */
    public intensity: number,
  ) {}
}
