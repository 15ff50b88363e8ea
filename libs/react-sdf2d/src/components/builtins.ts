import {
  Capsule as CapsuleShape,
  CircleLight as CircleLightSource,
  Circle as CircleShape,
  ColorfulCircle as ColorfulCircleShape,
  DirectionalLight as DirectionalLightSource,
  Droplet as DropletShape,
  Flashlight as FlashlightSource,
  Hexagon as HexagonShape,
  InvertedTunnel as InvertedTunnelShape,
  LineLight as LineLightSource,
  MetaCircle as MetaCircleShape,
  NoisyPolygon as NoisyPolygonShape,
  Polygon as PolygonShape,
  RotatedRectangle as RotatedRectangleShape,
  RoundedBox as RoundedBoxShape,
  SpotLight as SpotLightSource,
} from 'three-sdf2d';
import { toVector2, type Vector2Input } from '../props/apply-props.js';
import { createSdfComponent, type SdfComponentProps } from './create-sdf-component.js';

// One line per built-in: the component is the class's fields as props (see createSdfComponent).

/** `<Circle center={[x, y]} radius={r} color="…" />` — three-sdf2d's {@link CircleShape | Circle}. */
export const Circle = createSdfComponent(CircleShape, { displayName: 'Circle' });
/** A circle coloured by `paletteIndex` (an entry of `settings.palette`). */
export const ColorfulCircle = createSdfComponent(ColorfulCircleShape, { displayName: 'ColorfulCircle' });
/** A circle that melts into nearby MetaCircles (smooth union). */
export const MetaCircle = createSdfComponent(MetaCircleShape, { displayName: 'MetaCircle' });
/** A flat-topped regular hexagon; `radius` is centre to corner. */
export const Hexagon = createSdfComponent(HexagonShape, { displayName: 'Hexagon' });
/** A rectangle of full extent `size`, turned by `rotation` radians counter-clockwise. */
export const RotatedRectangle = createSdfComponent(RotatedRectangleShape, {
  displayName: 'RotatedRectangle',
});
/** A rotated rectangle with rounded corners (`cornerRadius`). */
export const RoundedBox = createSdfComponent(RoundedBoxShape, { displayName: 'RoundedBox' });
/** A segment `from`–`to` thickened by `radius`. */
export const Capsule = createSdfComponent(CapsuleShape, { displayName: 'Capsule' });
/** A tapered capsule (`fromRadius` at `from`, `toRadius` at `to`). */
export const Droplet = createSdfComponent(DropletShape, { displayName: 'Droplet' });
/** Empty space carved out of solid: a noisy tapered tunnel; walls are everywhere outside tunnels. */
export const InvertedTunnel = createSdfComponent(InvertedTunnelShape, { displayName: 'InvertedTunnel' });

/** Props of {@link Polygon}: the vertex list is required; its length picks the GPU type. */
export type PolygonProps = SdfComponentProps<PolygonShape, { vertices: readonly Vector2Input[] }>;
/** Props of {@link NoisyPolygon}. */
export type NoisyPolygonProps = SdfComponentProps<NoisyPolygonShape, { vertices: readonly Vector2Input[] }>;

/**
 * A simple polygon. Moving vertices updates in place; changing their count creates a new drawable
 * (each count is its own shader type).
 */
export const Polygon = createSdfComponent<PolygonShape, PolygonProps>(PolygonShape, {
  create: (props) => new PolygonShape(props.vertices.map(toVector2)),
  identity: (props) => props.vertices.length,
  displayName: 'Polygon',
});

/** A polygon with a noise-displaced outline; animate `noiseOffset` to make it move. */
export const NoisyPolygon = createSdfComponent<NoisyPolygonShape, NoisyPolygonProps>(NoisyPolygonShape, {
  create: (props) => new NoisyPolygonShape(props.vertices.map(toVector2)),
  identity: (props) => props.vertices.length,
  displayName: 'NoisyPolygon',
});

/** An omnidirectional light: radiance `color / (d / intensity + 1)²`, shadows traced toward `center`. */
export const CircleLight = createSdfComponent(CircleLightSource, { displayName: 'CircleLight' });
/** A cone light pointing along `direction`, faded in over `startCutoff`. */
export const Flashlight = createSdfComponent(FlashlightSource, { displayName: 'Flashlight' });
/** A cone light: `angle` (half angle, radians) around `direction`, soft over `penumbra`; set `range` for short light lists. */
export const SpotLight = createSdfComponent(SpotLightSource, { displayName: 'SpotLight' });
/** Parallel light over the whole view travelling along `direction`; shadows traced `shadowDistance` back. */
export const DirectionalLight = createSdfComponent(DirectionalLightSource, {
  displayName: 'DirectionalLight',
});
/** A glowing segment `center`–`to` (tube `radius`) with soft shadows from its whole length. */
export const LineLight = createSdfComponent(LineLightSource, { displayName: 'LineLight' });
