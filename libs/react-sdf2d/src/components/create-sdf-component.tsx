import { type ReactNode, type Ref, useImperativeHandle, useLayoutEffect, useMemo, useRef } from 'react';
import type { Drawable } from 'three-sdf2d';
import { useSdfLayer } from '../context.js';
import { applyChangedProps, type DrawableFieldProps } from '../props/apply-props.js';

/** Props of a component made by {@link createSdfComponent}: the drawable's fields, plus `ref`. */
export type SdfComponentProps<T extends Drawable, Extra = object> = DrawableFieldProps<T> &
  Extra & {
    /** Receives the drawable itself: mutate its fields in `useFrame` to animate without re-rendering. */
    ref?: Ref<T>;
  };

/** Options of {@link createSdfComponent} for drawables whose constructor needs arguments. */
export interface SdfComponentOptions<T extends Drawable, P> {
  /** Builds the drawable from the first props (and again whenever {@link identity} changes). */
  create: (props: P) => T;
  /**
   * A value that, when it changes, needs a new drawable instead of an in-place update (e.g. a
   * polygon's vertex count, which selects its GPU type). @defaultValue nothing: never recreated
   */
  identity?: (props: P) => unknown;
  /** Props consumed by `create` only, not written onto the drawable's fields. */
  constructorProps?: readonly string[];
  /** Shown in React DevTools. */
  displayName?: string;
}

/** A component made by {@link createSdfComponent}. */
export type SdfComponent<P> = ((props: P) => ReactNode) & { displayName?: string };

const alwaysSkipped = ['ref', 'children', 'key'];

/**
 * Turns a shape or light class (built-in, or from three-sdf2d's `defineShape` / `defineLight`) into a
 * React component. The drawable is created once; prop changes are copied into its fields in place
 * (Vector2 / Color objects are reused, no allocation) and re-request a frame, so it works with
 * `frameloop="demand"`. Unmounting removes it from the layer.
 *
 * @example
 * ```tsx
 * class Ring extends Shape { readonly descriptor = ringDescriptor; center = new Vector2(); radius = 10; width = 2; }
 * const SdfRing = createSdfComponent(Ring);
 * <SdfRing center={[0, 0]} radius={40} width={4} color="orange" />
 * ```
 */
export function createSdfComponent<T extends Drawable>(
  DrawableClass: new () => T,
  options?: Partial<SdfComponentOptions<T, SdfComponentProps<T>>>,
): SdfComponent<SdfComponentProps<T>>;
export function createSdfComponent<T extends Drawable, P extends object>(
  DrawableClass: abstract new (...args: never[]) => T,
  options: SdfComponentOptions<T, P>,
): SdfComponent<P & { ref?: Ref<T> }>;
export function createSdfComponent<T extends Drawable, P extends object>(
  DrawableClass: abstract new (...args: never[]) => T,
  options: Partial<SdfComponentOptions<T, P>> = {},
): SdfComponent<P & { ref?: Ref<T> }> {
  const create = options.create ?? (() => new (DrawableClass as unknown as new () => T)());
  const identity = options.identity ?? (() => 0);
  const skip = new Set([...alwaysSkipped, ...(options.constructorProps ?? [])]);

  function SdfDrawable(props: P & { ref?: Ref<T> }): ReactNode {
    const layer = useSdfLayer(SdfDrawable.displayName);
    const id = identity(props);
    // A CPU object only (GPU resources live in the layer), so creating it during render is
    // StrictMode-safe: a discarded duplicate holds nothing to dispose.
    // biome-ignore lint/correctness/useExhaustiveDependencies: recreated on identity change only.
    const drawable = useMemo(() => create(props), [id]);
    const applied = useRef<{ drawable: T | null; props: Record<string, unknown> }>({
      drawable: null,
      props: {},
    });

    // Runs after every render, but writes only props that changed (see applyChangedProps).
    useLayoutEffect(() => {
      const state = applied.current;
      if (state.drawable !== drawable) {
        state.drawable = drawable;
        state.props = {};
      }
      const written = applyChangedProps(drawable, props as Record<string, unknown>, state.props, skip);
      if (written < 0) {
        throw new Error(
          `react-sdf2d: <${SdfDrawable.displayName}> got a prop that cannot change in place; give createSdfComponent an identity() for it.`,
        );
      }
      if (written > 0) layer.invalidate();
    });

    useLayoutEffect(() => {
      layer.add(drawable);
      return () => layer.remove(drawable);
    }, [layer, drawable]);

    useImperativeHandle(props.ref, () => drawable, [drawable]);
    return null;
  }
  SdfDrawable.displayName = options.displayName ?? DrawableClass.name;
  return SdfDrawable;
}
