/**
 * react-sdf2d: @react-three/fiber components for three-sdf2d — 2D signed-distance-field scenes with
 * soft shadows, written as JSX.
 * @see ../README.md
 */

/** A shape or light (three-sdf2d's own type, re-exported). */
export type { Drawable } from 'three-sdf2d';
export {
  Capsule,
  Circle,
  CircleLight,
  ColorfulCircle,
  DirectionalLight,
  Droplet,
  Flashlight,
  Hexagon,
  InvertedTunnel,
  LineLight,
  MetaCircle,
  NoisyPolygon,
  type NoisyPolygonProps,
  Polygon,
  type PolygonProps,
  RotatedRectangle,
  RoundedBox,
  SpotLight,
} from './components/builtins.js';
export {
  createSdfComponent,
  type SdfComponent,
  type SdfComponentOptions,
  type SdfComponentProps,
} from './components/create-sdf-component.js';
export { SdfLayer, type SdfLayerProps } from './components/SdfLayer.js';
export { SdfQualityMonitor, type SdfQualityMonitorProps } from './components/SdfQualityMonitor.js';
export { SdfScene, type SdfSceneProps } from './components/SdfScene.js';
export type { SdfColorSettingKeys, SdfSettingsProp } from './components/settings-props.js';
export { SdfLayerContext } from './context.js';
export { useSdfInsights } from './hooks/insights.js';
export {
  type SdfQualityCallbacks,
  type SdfQualityChange,
  type SdfQualityState,
  useSdfQuality,
} from './hooks/quality.js';
export {
  type CoordinateConverter,
  useDisplayToWorld,
  usePointerWorld,
  useSdfLayerController,
  useSdfRenderer,
  useSdfTexture,
  useWorldToDisplay,
} from './hooks/renderer.js';
export { frameOrthographic } from './layer/camera.js';
export { SdfLayerController, type SdfLayerControllerOptions } from './layer/controller.js';
export { FrameClock, type FrameSink } from './layer/frame-clock.js';
export { resolveViewArea, type SdfViewArea } from './layer/view-area.js';
export {
  type DrawableFieldKeys,
  type DrawableFieldProps,
  type FieldInput,
  toVector2,
  type Vector2Input,
} from './props/apply-props.js';
