import type { Light, Shape, ShapeDescriptor } from 'three-sdf2d';

/**
 * Anything the SDF layer draws: a shape or a light from three-sdf2d (built-in or user-defined).
 *
 * Adapter: three-sdf2d declares `Shape.descriptor: ShapeDescriptor<this>` whose `lowerBound` is a
 * function-typed property (contravariant), so `Circle` is not assignable to `Shape` in strict TS. This
 * structural type accepts every shape subclass; drop it once three-sdf2d makes `lowerBound` a method.
 */
export type Drawable = Light | (Omit<Shape, 'descriptor'> & { readonly descriptor: ShapeDescriptor<never> });
