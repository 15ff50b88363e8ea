import type { LightDescriptor } from '../lights/descriptor.js';
import { lightStride } from '../lights/texture-layout.js';
import {
  centerOf,
  dispatch,
  lightDataChunk,
  lightSnippets,
  texelArguments,
  tileLightChunk,
  tileRunChunk,
} from './light-sums-glsl.js';

/** One branch of the relief dispatch: radiance, centre and the point the light comes from. */
function reliefBranch(type: LightDescriptor): string {
  const { declarations, args } = texelArguments(type.layout);
  const list = args.join(', ');
  const center = centerOf(type, args);
  const from = type.shadowTarget ? `light_${type.name}ShadowTarget(q, ${list})` : center;
  return `${declarations}
      radiance = light_${type.name}(q, ${list});
      center = ${center};
      from = ${from};`;
}

/**
 * Relief shading, compiled into the shading pass under `#define RELIEF` (only while some visible
 * shape has a relief, so scenes without one pay nothing). Inside such a shape the flat light sum is
 * replaced by Σ radiance × N·L at full shading resolution, over the pixel's tile of the light list.
 *
 * - N comes from the relief field: the sag s = W − z below the shape's top, N ∝ (∇s, 1) by central
 *   differences of the filtered field.
 * - L points to where each light shines from (its centre, or its shadow target: the nearest point
 *   of a line light, far against a directional light's direction), raised above the plane by the
 *   light's `height` (header.y) over that distance `len`, or 45° when the height is 0. The factor
 *   is normalised so a level surface (N = ẑ) gets exactly the flat radiance:
 *   max(0, N·L) / (ẑ·L) = max(0, n.z + (len / height) n.xy · l̂). At 45° a dome's rim facing a
 *   light is lit as the flat shape was, its slopes toward the light up to √2 brighter, the far
 *   side dark; a light high overhead shades it almost evenly, a low one rakes it.
 * Shadows inside shapes stay as sdf-2d has them (light penetration: unshadowed).
 */
export function reliefChunk(types: readonly LightDescriptor[]): string {
  const stride = lightStride(types);
  return /* glsl */ `
#ifdef RELIEF
precision highp int;
precision highp sampler2D;
uniform sampler2D u_reliefField; // sag (encoded like the field's magnitude), has-relief weight
uniform vec2 u_reliefTexelUv; // one field texel in uv
uniform vec2 u_reliefTexelWorld; // one field texel in world units
uniform vec2 u_viewSize;
uniform sampler2D u_lightData;
uniform sampler2D u_lightList;
uniform sampler2D u_lightTiles;
uniform float u_lightGrid;
${lightDataChunk}
${lightSnippets(types)}

float sdfSag(vec2 uv) {
  return sdfDecodeMagnitude(texture(u_reliefField, clamp(uv, vec2(0.0), u_fieldUvClamp)).r);
}

/** Unit surface normal of the relief at field uv (view space, z toward the viewer). */
vec3 sdfReliefNormal(vec2 uv) {
  vec2 e = vec2(u_reliefTexelUv.x, 0.0);
  vec2 f = vec2(0.0, u_reliefTexelUv.y);
  vec2 g = vec2((sdfSag(uv + e) - sdfSag(uv - e)) / u_reliefTexelWorld.x,
    (sdfSag(uv + f) - sdfSag(uv - f)) / u_reliefTexelWorld.y) * 0.5;
  return normalize(vec3(g, 1.0));
}

/** Σ radiance × normalised N·L of the lights that reach view-space point q. */
vec3 sdfReliefLight(vec2 q, vec3 n) {
  ${tileRunChunk}
  vec3 sum = vec3(0.0);
  for (int i = 0; i < count; i++) {
    ${tileLightChunk(stride)}
    vec3 radiance = vec3(0.0);
    vec2 center = vec2(0.0);
    vec2 from = vec2(0.0);
    ${dispatch(
      types,
      types.map((_, i) => i),
      reliefBranch,
    )}
    radiance *= 2.0 * fract(header.x) * reachWindow(distance(q, center), header.z, (flags >> 1) & 3);
    vec2 toward = from - q;
    float len = length(toward);
    vec2 l = len > 1e-4 ? toward / len : vec2(0.0);
    // Cotangent of the light's elevation: from its height, else 45°.
    float cotElevation = header.y > 0.0 ? len / header.y : 1.0;
    sum += radiance * max(0.0, n.z + cotElevation * dot(n.xy, l));
  }
  return sum;
}
#endif
`;
}
