import { useThree } from '@react-three/fiber';
import { useCallback } from 'react';
import { type Texture, Vector2 } from 'three';
import type { SdfRenderer } from 'three-sdf2d';
import { useSdfLayer } from '../context.js';
import type { SdfLayerController } from '../layer/controller.js';
import { copyVector2, type Vector2Input } from '../props/apply-props.js';

/**
 * The nearest layer's three-sdf2d {@link SdfRenderer}: its `settings`, `stats`, `view`, `shapes`,
 * `lights`. Call `invalidate()` from `useThree` after mutating it with `frameloop="demand"`.
 */
export function useSdfRenderer(): SdfRenderer {
  return useSdfLayer('useSdfRenderer()').sdf;
}

/** The layer's controller (renderer, autoscaler, frame clock): for advanced integrations. */
export function useSdfLayerController(): SdfLayerController {
  return useSdfLayer('useSdfLayerController()');
}

/** The texture of a `<SdfLayer mode="texture">` (sRGB, canvas-sized), e.g. for a material's `map`. */
export function useSdfTexture(): Texture {
  return useSdfLayer('useSdfTexture()').texture;
}

/** Converts between display (CSS px, origin top-left: DOM event offsets) and world (y-up). */
export type CoordinateConverter = (point: Vector2Input, target?: Vector2) => Vector2;

const scratch = new Vector2();

/**
 * A stable function mapping display coordinates (CSS px from the canvas's top-left, e.g.
 * `event.nativeEvent.offsetX/Y`) to world coordinates, for pointer picking. Pass a `target` to avoid
 * allocating.
 *
 * @example
 * ```tsx
 * const toWorld = useDisplayToWorld();
 * <div onPointerMove={(e) => light.current?.center.copy(toWorld([e.nativeEvent.offsetX, e.nativeEvent.offsetY]))} />
 * ```
 */
export function useDisplayToWorld(): CoordinateConverter {
  const layer = useSdfLayer('useDisplayToWorld()');
  return useCallback(
    (point, target = new Vector2()) => layer.sdf.displayToWorld(copyVector2(scratch, point), target),
    [layer],
  );
}

/** The inverse of {@link useDisplayToWorld}: world → display (CSS px, origin top-left), e.g. for HTML labels. */
export function useWorldToDisplay(): CoordinateConverter {
  const layer = useSdfLayer('useWorldToDisplay()');
  return useCallback(
    (point, target = new Vector2()) => layer.sdf.worldToDisplay(copyVector2(scratch, point), target),
    [layer],
  );
}

const display = new Vector2();

/**
 * A stable function returning r3f's current pointer in world coordinates (no allocation with a
 * `target`); r3f tracks the pointer over the canvas, so this works in `useFrame` without DOM handlers.
 *
 * @example
 * ```tsx
 * const pointer = usePointerWorld();
 * useFrame(() => light.current?.center.copy(pointer(scratch)));
 * ```
 */
export function usePointerWorld(): (target?: Vector2) => Vector2 {
  const layer = useSdfLayer('usePointerWorld()');
  const get = useThree((s) => s.get);
  return useCallback(
    (target = new Vector2()) => {
      const { pointer, size } = get();
      // r3f's pointer is normalised device coordinates (−1…1, y up) over the canvas.
      display.set(((pointer.x + 1) / 2) * size.width, ((1 - pointer.y) / 2) * size.height);
      return layer.sdf.displayToWorld(display, target);
    },
    [layer, get],
  );
}
