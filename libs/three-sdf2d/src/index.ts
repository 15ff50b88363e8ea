/**
 * three-sdf2d: 2D signed-distance-field scenes with soft shadows, rendered by three.js.
 *
 * @packageDocumentation
 * @document ../API.md
 */
export { ViewTransform } from './coordinates.js';
export {
  RotatedRectangle,
  RoundedBox,
  rotatedRectangleDescriptor,
  roundedBoxDescriptor,
} from './drawables/boxes.js';
export {
  Circle,
  ColorfulCircle,
  circleDescriptor,
  Hexagon,
  hexagonDescriptor,
  META_CIRCLE_SMOOTHING,
  MetaCircle,
  metaCircleDescriptor,
} from './drawables/circles.js';
export {
  type CombineMode,
  defineShape,
  type PropertyKind,
  type PropertyLayout,
  type PropertySpec,
  type ShapeDescriptor,
  type ShapeDescriptorInput,
} from './drawables/descriptor.js';
export {
  NoisyPolygon,
  type NoisyPolygonOptions,
  noisyPolygonDescriptor,
  Polygon,
  polygonDescriptor,
} from './drawables/polygons.js';
export type { Relief } from './drawables/relief.js';
export {
  Capsule,
  capsuleDescriptor,
  Droplet,
  dropletDescriptor,
  InvertedTunnel,
  invertedTunnelDescriptor,
} from './drawables/segments.js';
export { Shape, type ShapeColorOptions } from './drawables/shape.js';
export * from './effects/index.js';
export { GI_UNAVAILABLE_WARNING } from './gi/gi-state.js';
export { type CascadeLayout, cascadeCount, cascadeLayout, intervalStart } from './gi/layout.js';
export { builtinLightTypes } from './lights/builtin.js';
export { defineLight, Light, type LightDescriptor, type LightDescriptorInput } from './lights/descriptor.js';
export { DirectionalLight, directionalLightDescriptor } from './lights/directional-light.js';
export { LineLight, lineLightDescriptor } from './lights/line-light.js';
export {
  CircleLight,
  circleLightDescriptor,
  Flashlight,
  flashlightDescriptor,
} from './lights/point-lights.js';
export { falloffOrRange, falloffReach, INVISIBLE_LEVEL, LightReach, ReachWindow } from './lights/reach.js';
export { SpotLight, spotLightDescriptor } from './lights/spot-light.js';
export { type Drawable, SdfRenderer, type SdfRendererEventMap } from './renderer.js';
export * from './runtime/index.js';
export { SdfPass } from './sdf-pass.js';
export {
  defaultSettings,
  type FieldEncoding,
  type SdfFrameStats,
  type SdfRendererOptions,
  type SdfSettings,
} from './settings.js';
export * from './textures/index.js';
