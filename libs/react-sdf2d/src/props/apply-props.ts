import { Color, type ColorRepresentation, Vector2, type Vector2Like } from 'three';
import type { Relief } from 'three-sdf2d';

/** A 2D point or vector as a prop: a three `Vector2`, any `{ x, y }`, or a `[x, y]` tuple. */
export type Vector2Input = Vector2Like | readonly [x: number, y: number];

/** The prop type accepted for a drawable field of type `T`. */
export type FieldInput<T> = T extends Vector2
  ? Vector2Input
  : T extends Color
    ? ColorRepresentation
    : T extends readonly Vector2[]
      ? readonly Vector2Input[]
      : T extends number | boolean | string
        ? T
        : T extends Relief
          ? T
          : never;

/** Writable data fields of a drawable (methods, `descriptor` and unsupported types left out). */
export type DrawableFieldKeys<T> = {
  [K in keyof T]-?: K extends 'descriptor'
    ? never
    : T[K] extends (...args: never[]) => unknown
      ? never
      : [FieldInput<T[K]>] extends [never]
        ? never
        : K;
}[keyof T] &
  string;

/**
 * Props derived from a drawable's fields: `center` of type Vector2 becomes `center?: Vector2Input`,
 * `color: Color` becomes `color?: ColorRepresentation`, numbers and booleans stay as they are.
 */
export type DrawableFieldProps<T> = { [K in DrawableFieldKeys<T>]?: FieldInput<T[K]> };

/** Converts a {@link Vector2Input} into a new Vector2 (for constructors; updates copy in place). */
export function toVector2(input: Vector2Input): Vector2 {
  return copyVector2(new Vector2(), input);
}

/** Writes `input` into `target` without allocating. */
export function copyVector2(target: Vector2, input: Vector2Input): Vector2 {
  if (isTuple(input)) return target.set(input[0], input[1]);
  return target.set(input.x, input.y);
}

function isTuple(input: Vector2Input): input is readonly [number, number] {
  return Array.isArray(input);
}

function isVector2Input(value: unknown): value is Vector2Input {
  if (Array.isArray(value)) return value.length === 2 && typeof value[0] === 'number';
  return typeof value === 'object' && value !== null && 'x' in value && 'y' in value;
}

/**
 * Writes one prop value into the drawable field `key`, mutating Vector2 / Color / Vector2[] fields in
 * place so the renderer (and any ref holder) keeps seeing the same objects.
 * Returns false when the value cannot be applied in place (a vertex array changed length).
 */
export function applyField(target: object, key: string, value: unknown): boolean {
  const fields = target as Record<string, unknown>;
  const current = fields[key];
  if (current instanceof Vector2) {
    if (!isVector2Input(value))
      throw new TypeError(`react-sdf2d: prop "${key}" needs a Vector2, {x, y} or [x, y].`);
    copyVector2(current, value);
  } else if (current instanceof Color) {
    current.set(value as ColorRepresentation);
  } else if (Array.isArray(current) && Array.isArray(value)) {
    if (current.length !== value.length) return false;
    for (let i = 0; i < value.length; i++) {
      const item = current[i];
      if (item instanceof Vector2) copyVector2(item, value[i] as Vector2Input);
      else current[i] = value[i];
    }
  } else {
    fields[key] = value;
  }
  return true;
}

/**
 * Whether two prop values are equal by value: tuples and vertex lists element-wise, `{ x, y }` by
 * component, `{ kind, … }` option objects field by field, the rest with `Object.is`. Inline `center={[0, 0]}` is a new array at every render.
 */
export function samePropValue(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (Array.isArray(a) && Array.isArray(b)) {
    return a.length === b.length && a.every((item, i) => samePropValue(item, b[i]));
  }
  if (isXY(a) && isXY(b)) return Object.is(a.x, b.x) && Object.is(a.y, b.y);
  // Option objects such as `relief={{ kind: 'bevel', width: 4 }}`: by their (number/string) fields.
  if (isKind(a) && isKind(b)) {
    const ka = Object.keys(a);
    return ka.length === Object.keys(b).length && ka.every((k) => Object.is(a[k], b[k]));
  }
  return false;
}

function isKind(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value) && 'kind' in value;
}

function isXY(value: unknown): value is { x: unknown; y: unknown } {
  return typeof value === 'object' && value !== null && !Array.isArray(value) && 'x' in value && 'y' in value;
}

/**
 * Applies the props that changed since `previous` (compared by value, see {@link samePropValue}), so
 * a re-render with the same props leaves fields alone that an animation mutated through a ref.
 * `previous` is updated in place. Undefined props are skipped (the field keeps its value).
 * Returns the number of fields written, or −1 when a field could not be updated in place.
 */
export function applyChangedProps(
  target: object,
  props: Readonly<Record<string, unknown>>,
  previous: Record<string, unknown>,
  skip: ReadonlySet<string>,
): number {
  let written = 0;
  for (const key of Object.keys(props)) {
    if (skip.has(key)) continue;
    const value = props[key];
    if (value === undefined || (key in previous && samePropValue(previous[key], value))) continue;
    if (!(key in target))
      throw new TypeError(`react-sdf2d: ${target.constructor.name} has no field "${key}".`);
    if (!applyField(target, key, value)) return -1;
    previous[key] = value;
    written += 1;
  }
  return written;
}
