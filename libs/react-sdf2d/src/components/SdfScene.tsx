import { Canvas, type CanvasProps } from '@react-three/fiber';
import type { ReactNode } from 'react';
import type { ColorRepresentation } from 'three';
import { SdfLayer, type SdfLayerProps } from './SdfLayer.js';

/** Props of {@link SdfScene}. */
export interface SdfSceneProps extends SdfLayerProps {
  /**
   * Render into the surrounding @react-three/fiber `<Canvas>` instead of creating one (the same as
   * `<SdfLayer>`). @defaultValue false
   */
  embedded?: boolean;
  /** Shortcut for `settings.backgroundColor` (linear RGB floor colour, lit by the lights). */
  background?: ColorRepresentation;
  /** Shortcut for `settings.ambientLight`. */
  ambientLight?: ColorRepresentation;
  /**
   * Shortcut for `settings.globalIllumination`: radiance-cascade GI, lit by the `emission` of
   * shapes (`<Circle emission="orange" emissionIntensity={2} />`) and bounce light. Falls back to
   * direct light, with a console warning, where float render targets are missing. The other GI
   * settings go in `settings` (`settings={{ giBounce: 0.7, giTemporal: 0.5 }}`).
   * @defaultValue false
   */
  gi?: boolean;
  /** The own canvas's frame loop (ignored when embedded). @defaultValue 'always' */
  frameloop?: CanvasProps['frameloop'];
  /**
   * Props of the own `<Canvas>` (size it with `style`/`className`; it fills its parent). Defaults:
   * `flat` (no tone mapping on meshes drawn over the layer), `gl={{ antialias: false }}` (the SDF
   * layer antialiases itself), `dpr={1}` unless `settings.enableHighDpiRendering`.
   */
  canvas?: Omit<CanvasProps, 'children' | 'frameloop'>;
}

/**
 * A complete SDF scene: its own @react-three/fiber `<Canvas>` with an {@link SdfLayer} in it, or, with
 * `embedded`, just the layer inside your canvas. Children are shapes, lights and any r3f content.
 *
 * @example
 * ```tsx
 * <SdfScene view={{ center: [0, 0], height: 400 }} background="#203040" canvas={{ style: { height: 300 } }}>
 *   <Circle center={[0, 0]} radius={60} color="tomato" />
 *   <CircleLight center={[120, 120]} color="white" intensity={2} />
 * </SdfScene>
 * ```
 */
export function SdfScene(props: SdfSceneProps): ReactNode {
  const {
    embedded = false,
    background,
    ambientLight,
    gi,
    frameloop = 'always',
    canvas,
    ...layerProps
  } = props;
  const settings =
    background === undefined && ambientLight === undefined && gi === undefined
      ? layerProps.settings
      : {
          ...layerProps.settings,
          ...(background === undefined ? {} : { backgroundColor: background }),
          ...(ambientLight === undefined ? {} : { ambientLight }),
          ...(gi === undefined ? {} : { globalIllumination: gi }),
        };
  const layer = <SdfLayer {...layerProps} {...(settings ? { settings } : {})} />;
  if (embedded) return layer;
  const highDpi = settings?.enableHighDpiRendering === true;
  return (
    <Canvas flat gl={{ antialias: false }} dpr={highDpi ? [1, 2] : 1} {...canvas} frameloop={frameloop}>
      {layer}
    </Canvas>
  );
}
