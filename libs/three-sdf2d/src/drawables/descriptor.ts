import type { Vector2 } from 'three';

/**
 * How a property reaches the GPU.
 * - `position`: a world point (Vector2); moved into view space on the CPU (in float64) before upload.
 * - `vector`: a Vector2 that is not a point (a size, a direction); uploaded as is.
 * - `float`: a number.
 * - `color`: a three.js Color (vec3, linear RGB).
 */
export type PropertyKind = 'position' | 'vector' | 'float' | 'color';

/** A property declaration: a kind, or a kind with a fixed array length (e.g. polygon vertices). */
export type PropertySpec = PropertyKind | { readonly kind: 'position' | 'vector'; readonly count: number };

/** How the objects of one shape type join the scene's field. */
export type CombineMode =
  | 'union'
  /** Exponential smooth union, `smoothing` in world units (the blend reach). */
  | { readonly mode: 'smooth'; readonly smoothing: number }
  /** The shape is empty space carved out of solid (tunnels, caves): field = −min(dᵢ). */
  | 'inverted';

/** Everything the renderer needs to draw a user or built-in shape type. */
export interface ShapeDescriptorInput<S> {
  /** Unique GLSL-safe identifier, e.g. `'circle'`. */
  readonly name: string;
  /** Property name → kind; the GLSL function receives them in this order after `p`. */
  readonly properties: Readonly<Record<string, PropertySpec>>;
  /**
   * GLSL defining `float sdf(vec2 p, ...properties)` returning the signed distance in world units
   * (p is in view space: world minus the view centre). Array properties arrive as `vec2 name[count]`.
   * Helper functions are allowed; every identifier starting with `sdf` is renamed per shape type.
   * `worldPosition(p)` gives the world position (for noise look-ups).
   */
  readonly glsl: string;
  /** A CPU lower bound of the distance from world point `p` to the shape; must never exceed the truth. */
  readonly lowerBound: (shape: S, p: Vector2) => number;
  /**
   * Optional CPU upper bound of the distance from `p`: must never be below the truth (for a shape
   * containing a disc, the distance to that disc). Tiles then skip objects that cannot be the
   * nearest anywhere in them, which matters in crowded scenes. Ignored for inverted types.
   */
  readonly upperBound?: (shape: S, p: Vector2) => number;
  /**
   * Optional radius of the largest disc inside the shape (the depth of its deepest point): the
   * height a `'dome'` relief rises to. Without it a dome rises over the field's clamp distance.
   */
  readonly innerRadius?: (shape: S) => number;
  /** @defaultValue `'union'` */
  readonly combine?: CombineMode;
  /** Names of `settings.textures` entries the GLSL samples as `uniform sampler2D <name>`. */
  readonly textures?: readonly string[];
  /** Per-tile counts that get their own shader variant. @defaultValue `[0, 1, 2, 4, 8, 16, 32]` */
  readonly steps?: readonly number[];
}

/** A compiled description of a shape type, made by {@link defineShape}. */
export interface ShapeDescriptor<S = unknown> {
  readonly kind: 'shape';
  readonly name: string;
  readonly properties: Readonly<Record<string, PropertySpec>>;
  readonly glsl: string;
  readonly combine: CombineMode;
  readonly textures: readonly string[];
  readonly steps: readonly number[];
  /** vec4 slots per object, colour included. */
  readonly slots: number;
  /** Property layout inside the object's block. */
  readonly layout: ReadonlyArray<PropertyLayout>;
  /** CPU lower bound (method syntax: a descriptor of a subclass is a descriptor of Shape). */
  lowerBound(shape: S, p: Vector2): number;
  /** CPU upper bound; `Infinity` when the type gives none. */
  upperBound(shape: S, p: Vector2): number;
  /** Inner radius for a dome relief; −1 when the type gives none. */
  innerRadius(shape: S): number;
}

/** Where a property sits in an object's packed vec4 data. */
export interface PropertyLayout {
  readonly name: string;
  readonly kind: PropertyKind;
  /** Float offset inside the object's block (after the colour slot). */
  readonly offset: number;
  /** Number of elements (1 for scalars and single vectors). */
  readonly count: number;
  readonly isArray: boolean;
}

/** Names of user types and their properties become GLSL identifiers: a letter, then letters and digits. */
export const glslIdentifier = /^[A-Za-z][A-Za-z0-9]*$/;

/**
 * Packs properties into vec4 slots: vec2s never straddle a slot, floats fill gaps. A colour takes a
 * whole slot, or with `compactColor` three floats of one (a float may fill the fourth): lights use
 * that, so a circle light's data is two texels.
 */
export function layoutProperties(
  properties: Readonly<Record<string, PropertySpec>>,
  compactColor = false,
): {
  layout: PropertyLayout[];
  floats: number;
} {
  const layout: PropertyLayout[] = [];
  let cursor = 0;
  for (const [name, spec] of Object.entries(properties)) {
    if (!glslIdentifier.test(name))
      throw new Error(`three-sdf2d: property name "${name}" must be alphanumeric`);
    const kind = typeof spec === 'string' ? spec : spec.kind;
    const count = typeof spec === 'string' ? 1 : spec.count;
    const isArray = typeof spec !== 'string';
    if (kind === 'float') {
      layout.push({ name, kind, offset: cursor, count: 1, isArray: false });
      cursor += 1;
    } else if (kind === 'color') {
      if (!compactColor || cursor % 4 > 1) cursor = Math.ceil(cursor / 4) * 4;
      layout.push({ name, kind, offset: cursor, count: 1, isArray: false });
      cursor += compactColor ? 3 : 4;
    } else {
      if (cursor % 2 === 1) cursor += 1;
      layout.push({ name, kind, offset: cursor, count, isArray });
      cursor += 2 * count;
    }
  }
  return { layout, floats: cursor };
}

/**
 * Defines a shape type from a GLSL distance function, a property→uniform mapping, a CPU lower bound
 * and a combination mode. Instances are any {@link Shape} whose `descriptor` is the result.
 *
 * @example
 * ```ts
 * const ring = defineShape<Ring>({
 *   name: 'ring',
 *   properties: { center: 'position', radius: 'float', width: 'float' },
 *   glsl: 'float sdf(vec2 p, vec2 c, float r, float w) { return abs(length(p - c) - r) - w; }',
 *   lowerBound: (s, p) => Math.abs(p.distanceTo(s.center) - s.radius) - s.width,
 * });
 * ```
 */
export function defineShape<S>(input: ShapeDescriptorInput<S>): ShapeDescriptor<S> {
  if (!glslIdentifier.test(input.name))
    throw new Error(`three-sdf2d: shape name "${input.name}" must be alphanumeric`);
  if (!/\bsdf\s*\(/.test(input.glsl))
    throw new Error(`three-sdf2d: shape "${input.name}" GLSL must define sdf(...)`);
  const { layout, floats } = layoutProperties(input.properties);
  return {
    kind: 'shape',
    name: input.name,
    properties: input.properties,
    glsl: input.glsl,
    lowerBound: input.lowerBound,
    upperBound: input.upperBound ?? (() => Number.POSITIVE_INFINITY),
    innerRadius: input.innerRadius ?? (() => -1),
    combine: input.combine ?? 'union',
    textures: input.textures ?? [],
    steps: input.steps ?? [0, 1, 2, 4, 8, 16, 32],
    slots: 1 + Math.ceil(floats / 4),
    layout,
  };
}
