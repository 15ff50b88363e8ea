import { createContext, useContext } from 'react';
import type { SdfLayerController } from './layer/controller.js';

/** The controller of the nearest `<SdfLayer>` / `<SdfScene>`; null outside one. */
export const SdfLayerContext = createContext<SdfLayerController | null>(null);

/**
 * The nearest layer's controller. Throws a message naming the fix when used outside a layer, because
 * a shape that silently draws nowhere is harder to debug.
 */
export function useSdfLayer(caller = 'This hook'): SdfLayerController {
  const layer = useContext(SdfLayerContext);
  if (!layer) {
    throw new Error(
      `react-sdf2d: ${caller} must be used inside <SdfScene> or <SdfLayer> (which must itself be inside an @react-three/fiber <Canvas>).`,
    );
  }
  return layer;
}
