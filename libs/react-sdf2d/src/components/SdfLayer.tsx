import { useFrame, useThree } from '@react-three/fiber';
import { type ReactNode, useEffect, useLayoutEffect, useRef, useState } from 'react';
import { defaultSettings, type SdfRenderer } from 'three-sdf2d';
import { SdfLayerContext } from '../context.js';
import { SdfLayerController, type SdfLayerControllerOptions } from '../layer/controller.js';
import type { SdfViewArea } from '../layer/view-area.js';
import { applySettings, type SdfSettingsProp } from './settings-props.js';

/** Props of {@link SdfLayer}. */
export interface SdfLayerProps {
  /** Shapes, lights, hooks' consumers, and any ordinary r3f content. */
  children?: ReactNode;
  /** three-sdf2d settings; changed fields are applied in place and redraw (also on demand). */
  settings?: SdfSettingsProp;
  /** World rectangle shown. @defaultValue one world unit per CSS pixel, origin bottom-left */
  view?: SdfViewArea;
  /**
   * - `'screen'`: the layer takes over rendering (useFrame priority {@link renderPriority}): it draws
   *   the SDF scene into the canvas, then the r3f scene on top (the SDF layer as the background).
   * - `'texture'`: it draws into a linear texture before anyone renders (priority −1), sets it as
   *   `scene.background` (unless {@link setBackground} is false) and leaves rendering to r3f or
   *   an EffectComposer. Read the texture with `useSdfTexture()`.
   * @defaultValue 'screen'
   */
  mode?: 'screen' | 'texture';
  /** Screen mode's useFrame priority; a positive value switches off r3f's own render. @defaultValue 1 */
  renderPriority?: number;
  /** Screen mode: draw the r3f scene over the SDF image. @defaultValue true */
  renderScene?: boolean;
  /** Texture mode: assign the texture to `scene.background`. @defaultValue true */
  setBackground?: boolean;
  /**
   * Motion blur: weight of the previous frame, 0 (off) to 1 (sdf-2d's `motionBlur`, which defaulted
   * to 0.3). Blends the SDF image only, not meshes drawn over it. @defaultValue 0
   */
  motionBlur?: number;
  /** Quality autoscaler options, or false to keep the scales fixed. Read once. @defaultValue true */
  autoscale?: SdfLayerControllerOptions['autoscale'];
  /** Extra shape/light types and palette size. Read once (a new renderer needs a remount). */
  rendererOptions?: SdfLayerControllerOptions['renderer'];
  /**
   * Keep r3f's default camera, when orthographic, framed on the view area, so meshes placed at world
   * coordinates line up with the SDF scene (z stays yours). @defaultValue false
   */
  syncCamera?: boolean;
  /** Called with the renderer once it exists (and again if it is recreated). */
  onCreated?: (sdf: SdfRenderer) => void;
}

/**
 * The SDF layer inside an existing @react-three/fiber `<Canvas>`: creates a three-sdf2d renderer on
 * r3f's WebGLRenderer, keeps it sized to the canvas and draws it every frame (or on `invalidate()`
 * with `frameloop="demand"`). Its children render once the renderer exists.
 *
 * @example
 * ```tsx
 * <Canvas flat>
 *   <SdfLayer view={{ center: [0, 0], height: 400 }}>
 *     <SdfCircle center={[0, 0]} radius={50} color="tomato" />
 *     <SdfCircleLight center={[80, 80]} color="white" intensity={1} />
 *   </SdfLayer>
 *   <mesh><boxGeometry /></mesh>
 * </Canvas>
 * ```
 */
export function SdfLayer(props: SdfLayerProps): ReactNode {
  const { mode = 'screen', renderPriority = 1, renderScene = true, setBackground = true } = props;
  const gl = useThree((s) => s.gl);
  const size = useThree((s) => s.size);
  const dpr = useThree((s) => s.viewport.dpr);
  const invalidate = useThree((s) => s.invalidate);
  const scene = useThree((s) => s.scene);
  const [layer, setLayer] = useState<SdfLayerController | null>(null);
  const startup = useRef(props);
  startup.current = props;
  const appliedSettings = useRef<Record<string, unknown>>({});

  // GPU objects are created in an effect, where React guarantees the cleanup (StrictMode included).
  useEffect(() => {
    const { autoscale, rendererOptions, settings, onCreated } = startup.current;
    const controller = new SdfLayerController(gl, {
      ...(rendererOptions ? { renderer: rendererOptions } : {}),
      ...(autoscale !== undefined ? { autoscale } : {}),
      // GI at mount picks the autoscaler's ladder (it also scales the cascades); a later toggle swaps it.
      ...(settings?.globalIllumination
        ? {
            settings: {
              globalIllumination: true,
              giProbeSpacing: settings.giProbeSpacing ?? defaultSettings().giProbeSpacing,
            },
          }
        : {}),
      invalidate: () => invalidate(),
    });
    appliedSettings.current = {};
    applySettings(controller.sdf.settings, settings, appliedSettings.current);
    setLayer(controller);
    onCreated?.(controller.sdf);
    return () => {
      controller.dispose();
      setLayer((current) => (current === controller ? null : current));
    };
  }, [gl, invalidate]);

  useLayoutEffect(() => {
    if (layer && applySettings(layer.sdf.settings, props.settings, appliedSettings.current))
      layer.invalidate();
  });

  useLayoutEffect(() => {
    if (!layer) return;
    layer.motionBlur = props.motionBlur ?? 0;
    layer.invalidate();
  }, [layer, props.motionBlur]);
  useLayoutEffect(() => layer?.setSize(size.width, size.height, dpr), [layer, size.width, size.height, dpr]);
  useLayoutEffect(() => layer?.setView(props.view), [layer, props.view]);

  useLayoutEffect(() => {
    if (!layer || mode !== 'texture' || !setBackground) return;
    const previous = scene.background;
    scene.background = layer.texture;
    layer.invalidate();
    return () => {
      if (scene.background === layer.texture) scene.background = previous;
    };
  }, [layer, mode, setBackground, scene]);

  useFrame(
    (state) => {
      if (!layer || layer.isDisposed) return;
      layer.recordFrame(performance.now(), state.frameloop === 'always');
      if (props.syncCamera) layer.frameCamera(state.camera);
      if (mode === 'texture') {
        layer.renderToTexture();
        return;
      }
      layer.renderToScreen();
      if (renderScene) layer.renderSceneOver(state.scene, state.camera);
    },
    mode === 'texture' ? -1 : renderPriority,
  );

  return layer ? <SdfLayerContext value={layer}>{props.children}</SdfLayerContext> : null;
}
