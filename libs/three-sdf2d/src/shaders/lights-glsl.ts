import type { LightDescriptor } from '../lights/descriptor.js';
import { outputChunk, renameSnippet, unpackArguments } from './pack-glsl.js';

export const fullScreenVertexShader = /* glsl */ `
precision highp float;
in vec3 position;
out vec2 vUv;
void main() {
  vUv = position.xy * 0.5 + 0.5;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
`;

export const lightDataUniform = (t: LightDescriptor) => `u_light_${t.name}`;
export const lightCountUniform = (t: LightDescriptor) => `u_light_${t.name}Count`;

/**
 * Decoding of the stored field (world units, sign flipped for inverted worlds) and encoding of the
 * light sums: scaled for float targets; companded for 8-bit ones, where the field is stored as
 * d / (|d| + K) with K = u_fieldUnscale (clamp / 8) and light sums x as sqrt(x / (1 + x)).
 */
function storageChunk(byteField: boolean): string {
  return byteField
    ? `float sdfDecodeField(float raw) { float t = 2.0 * raw - 1.0; return u_inverted * u_fieldUnscale * t / max(1.0 - abs(t), 1e-3); }
vec4 sdfEncodeLight(vec3 x) { return vec4(sqrt(x / (1.0 + x)), 1.0); }
vec3 sdfDecodeLight(vec4 e) { vec3 y = e.rgb * e.rgb; return y / max(1.0 - y, 1e-3); }`
    : `float sdfDecodeField(float raw) { return u_inverted * u_fieldUnscale * raw; }
vec4 sdfEncodeLight(vec3 x) { return vec4(x, 1.0); }
vec3 sdfDecodeLight(vec4 e) { return e.rgb; }`;
}

/** A light type with its uniform array length. */
export interface LightPart {
  readonly type: LightDescriptor;
  readonly max: number;
}

function centerArgument(t: LightDescriptor, args: string[]): string {
  return args[t.layout.findIndex((p) => p.name === 'center')]!;
}

/** Declarations of the light pass: field look-up and light functions. */
function common(parts: readonly LightPart[], byteField: boolean): string {
  return /* glsl */ `
precision highp float;
precision highp int;
in vec2 vUv;
uniform sampler2D u_colorField;
uniform sampler2D u_distanceField;
uniform vec2 u_fieldUvScale; // used part of the (growing) field texture
uniform vec2 u_fieldUvClamp; // last texel centre of that part
uniform float u_fieldUnscale;
uniform float u_inverted;
uniform vec2 u_viewSize;
${storageChunk(byteField)}
float field(vec2 p) {
  vec2 uv = min((p / u_viewSize + 0.5) * u_fieldUvScale, u_fieldUvClamp);
  return sdfDecodeField(texture(u_distanceField, uv).r);
}
${parts
  .map(
    ({ type, max }) => `uniform vec4 ${lightDataUniform(type)}[${max * type.slots}];
uniform int ${lightCountUniform(type)};
${renameSnippet(type.glsl, 'light', type.name)}`,
  )
  .join('\n')}
`;
}

/** Loop over one type's lights; `body` sees `radiance` and `center`. */
function lightLoop({ type, max }: LightPart, body: string): string {
  const arr = lightDataUniform(type);
  const { declarations, args } = unpackArguments(arr, type.layout);
  return `for (int i = 0; i < ${max}; i++) {
    if (i >= ${lightCountUniform(type)}) break;
    int b = i * ${type.slots};
    ${declarations}
    vec3 radiance = light_${type.name}(p, ${args.join(', ')}) * ${arr}[b].x;
    vec2 center = ${centerArgument(type, args)};
    ${body}
  }`;
}

/** Radiance below this (per channel) is not worth a shadow trace. */
const WEAK = '0.002';

/**
 * Light pass, run at reduced resolution (the traces are most of a frame's cost and soft light is
 * smooth): every light's radiance, with and without sdf-2d's heuristic soft-shadow trace, summed
 * into two half-float attachments. The shading pass then reads two texels per pixel whatever the
 * number of lights. Texels just inside an object trace from just outside its nearest edge, so
 * bilinear upsampling has no halo at edges.
 */
export function shadowFragmentShader(
  parts: readonly LightPart[],
  steps: number,
  byteField = false,
  occluderNearestLight = false,
): string {
  return /* glsl */ `${common(parts, byteField)}
#define SHADOW_TRACE_COUNT ${steps}
${occluderNearestLight ? '#define OCCLUDER_NEAREST_LIGHT' : ''}
uniform float u_texelWorld; // world size of one light texel
uniform vec2 u_fieldUsed; // field texels in use
uniform vec2 u_worldToFieldTexel;
uniform float u_nearestSlack; // half a field texel diagonal, world units
uniform float u_crossStep; // smallest step through an occluder, world units
layout(location = 0) out vec4 outShadowed;
layout(location = 1) out vec4 outUnshadowed;

// The march reads the nearest field texel: one read instead of four filtered ones. A point is up
// to half a texel diagonal (u_nearestSlack) from that texel's centre, so the first read, taken
// just outside a surface, may say "inside": the ray then creeps on by the slack.
float marchField(vec2 texel) {
  ivec2 t = ivec2(clamp(texel, vec2(0.0), u_fieldUsed - 1.0));
  return sdfDecodeField(texelFetch(u_distanceField, t, 0).r);
}

// sdf-2d's heuristic: a ray from p stopped by an occluder r away lets (r / L)^0.3 through, so a
// shadow fades with distance from its occluder. Stopping at the first occluder (the default) lets
// an object standing in another's shadow cast a second, darker shadow inside it. With
// OCCLUDER_NEAREST_LIGHT the ray crosses occluders and the one nearest the light decides.
float shadowTransparency(vec2 p, vec2 lightCenter) {
  vec2 toLight = lightCenter - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 direction = toLight / lightDistance;
  vec2 start = p * u_worldToFieldTexel + 0.5 * u_fieldUsed;
  vec2 step = direction * u_worldToFieldTexel;
  float rayLength = 0.0;
#ifndef OCCLUDER_NEAREST_LIGHT
  for (int j = 0; j < SHADOW_TRACE_COUNT; j++) {
    float d = marchField(start + step * rayLength);
    // Early outs: stuck inside (the ray stops growing) or reached the light (saturates at 1).
    if (d <= 0.0 && j > 0) break;
    rayLength += max(d, u_nearestSlack);
    if (rayLength >= lightDistance) return 1.0;
  }
  return min(1.0, pow(rayLength / lightDistance, 0.3));
#else
  float lastHit = -1.0; // where the ray last entered an occluder
  bool inside = false;
  // Unoccluded rays get SHADOW_TRACE_COUNT steps (their penumbra depends on it); once a ray is
  // occluded it gets as many again to look for occluders nearer the light.
  for (int j = 0; j < 2 * SHADOW_TRACE_COUNT; j++) {
    if (j >= SHADOW_TRACE_COUNT && lastHit < 0.0) break;
    float d = marchField(start + step * rayLength);
    bool hit = d <= 0.0 && j > 0;
    if (hit && !inside) lastHit = rayLength;
    inside = hit;
    // Inside, -d is the way out (at least u_crossStep, so the exit is not approached forever).
    rayLength += hit ? max(-d, u_crossStep) : max(d, u_nearestSlack);
    if (rayLength >= lightDistance) break;
  }
  // Unoccluded: lit if the light was reached, else a penumbra from how far the ray got.
  float r = lastHit >= 0.0 ? lastHit : min(rayLength, lightDistance);
  return min(1.0, pow(r / lightDistance, 0.3));
#endif
}

void main() {
  vec2 p = (vUv - 0.5) * u_viewSize;
  float d = field(p);
  // Deep inside, only the unshadowed sum is ever read (light penetration).
  bool deep = -d > 2.0 * u_texelWorld;
  if (d < 0.0 && !deep) {
    vec2 e = vec2(u_texelWorld, 0.0);
    vec2 g = vec2(field(p + e.xy) - field(p - e.xy), field(p + e.yx) - field(p - e.yx));
    p += normalize(g + 1e-6) * (-d + 0.5 * u_texelWorld);
  }
  vec3 shadowed = vec3(0.0);
  vec3 unshadowed = vec3(0.0);
  ${parts
    .map((part) =>
      lightLoop(
        part,
        `unshadowed += radiance;
    // Weak lights are not traced.
    bool traced = !deep && max(radiance.r, max(radiance.g, radiance.b)) >= ${WEAK};
    shadowed += traced ? radiance * shadowTransparency(p, center) : radiance;`,
      ),
    )
    .join('\n  ')}
  outShadowed = sdfEncodeLight(shadowed);
  outUnshadowed = sdfEncodeLight(unshadowed);
}
`;
}

/**
 * Shading pass at lighting resolution: background and objects lit by ambient light and the light
 * pass's sums (upsampled bilinearly), light penetration inside objects, antialiased edges, output
 * encoding and dithering. Its cost does not depend on the number of lights.
 */
export const lightsFragmentShader = (byteField = false) => /* glsl */ `
precision highp float;
in vec2 vUv;
uniform sampler2D u_colorField;
uniform sampler2D u_distanceField;
uniform vec2 u_fieldUvScale;
uniform vec2 u_fieldUvClamp;
uniform float u_fieldUnscale;
uniform float u_inverted;
uniform sampler2D u_shadowed;
uniform sampler2D u_unshadowed;
uniform vec2 u_lightUvScale; // used part of the (growing) light target
uniform vec2 u_lightUvClamp;
uniform float u_pixelSize;
uniform vec3 u_ambient;
uniform vec3 u_background;
uniform float u_backgroundOpacity;
uniform float u_penetration;
uniform bool u_encodeSrgb;
uniform bool u_dither;
out vec4 outColor;
${outputChunk}
${storageChunk(byteField)}

void main() {
  vec2 fieldUv = min(vUv * u_fieldUvScale, u_fieldUvClamp);
  float d = sdfDecodeField(texture(u_distanceField, fieldUv).r);
  vec4 objectColor = texture(u_colorField, fieldUv);
  vec2 lightUv = min(vUv * u_lightUvScale, u_lightUvClamp);
  vec3 shadowed = sdfDecodeLight(texture(u_shadowed, lightUv));
  vec3 unshadowed = sdfDecodeLight(texture(u_unshadowed, lightUv));
  // 1 inside, 0 outside, a ramp one output pixel wide across the edge.
  float coverage = clamp(0.5 - d / u_pixelSize, 0.0, 1.0);
  vec3 outside = u_background * (u_ambient + shadowed);
  vec3 inside = objectColor.rgb * (u_ambient + unshadowed) * u_penetration;
  float insideAlpha = coverage * objectColor.a;
  vec3 rgb = mix(outside, inside, insideAlpha);
  float alpha = mix(u_backgroundOpacity, 1.0, insideAlpha);
  outColor = sdfEncodeOutput(vec4(rgb, alpha));
}
`;

/** Upscaling copy used when the lighting pass runs below output resolution. */
export const blitFragmentShader = /* glsl */ `
precision highp float;
in vec2 vUv;
uniform sampler2D u_source;
uniform vec2 u_uvScale;
uniform bool u_encodeSrgb;
uniform bool u_dither;
out vec4 outColor;
${outputChunk}
void main() { outColor = sdfEncodeOutput(texture(u_source, vUv * u_uvScale)); }
`;
