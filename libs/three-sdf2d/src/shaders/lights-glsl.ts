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
export const lightBaseUniform = (t: LightDescriptor) => `u_light_${t.name}Base`;

/** A light type with its uniform array length. */
export interface LightPart {
  readonly type: LightDescriptor;
  readonly max: number;
}

function centerArgument(t: LightDescriptor, args: string[]): string {
  return args[t.layout.findIndex((p) => p.name === 'center')]!;
}

/** Declarations shared by the shadow and shading shaders: field look-up and light functions. */
function common(parts: readonly LightPart[]): string {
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
float field(vec2 p) {
  vec2 uv = min((p / u_viewSize + 0.5) * u_fieldUvScale, u_fieldUvClamp);
  return u_inverted * u_fieldUnscale * texture(u_distanceField, uv).r;
}
${parts
  .map(
    ({ type, max }) => `uniform vec4 ${lightDataUniform(type)}[${max * type.slots}];
uniform int ${lightCountUniform(type)};
uniform int ${lightBaseUniform(type)};
${renameSnippet(type.glsl, 'light', type.name)}`,
  )
  .join('\n')}
`;
}

/** Loop over one type's lights; `body` sees `radiance`, `center` and the global index `gi`. */
function lightLoop({ type, max }: LightPart, body: string): string {
  const arr = lightDataUniform(type);
  const { declarations, args } = unpackArguments(arr, type.layout);
  return `for (int i = 0; i < ${max}; i++) {
    if (i >= ${lightCountUniform(type)}) break;
    int b = i * ${type.slots};
    int gi = ${lightBaseUniform(type)} + i;
    ${declarations}
    vec3 radiance = light_${type.name}(p, ${args.join(', ')}) * ${arr}[b].x;
    vec2 center = ${centerArgument(type, args)};
    ${body}
  }`;
}

/** Radiance below this (per channel) is not worth a shadow trace. */
const WEAK = '0.002';

/**
 * Shadow pass, run at reduced resolution: for four lights at a time (`u_group`) writes the soft
 * shadow transparency of sdf-2d's heuristic trace into the four channels. Texels just inside an
 * object trace from just outside its nearest edge so bilinear upsampling has no halo at edges.
 */
export function shadowFragmentShader(parts: readonly LightPart[], steps: number): string {
  return /* glsl */ `${common(parts)}
#define SHADOW_TRACE_COUNT ${steps}
uniform int u_group;
uniform float u_texelWorld;
out vec4 outShadow;

float shadowTransparency(vec2 p, vec2 lightCenter) {
  vec2 toLight = lightCenter - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 direction = toLight / lightDistance;
  float rayLength = 0.0;
  for (int j = 0; j < SHADOW_TRACE_COUNT; j++) {
    float d = field(p + direction * rayLength);
    // Early outs: stuck inside (the ray stops growing) or reached the light (saturates at 1).
    if (d <= 0.0) break;
    rayLength += d;
    if (rayLength >= lightDistance) return 1.0;
  }
  return min(1.0, pow(rayLength / lightDistance, 0.3));
}

void main() {
  vec2 p = (vUv - 0.5) * u_viewSize;
  float d = field(p);
  vec4 shadow = vec4(1.0);
  outShadow = shadow;
  if (d < 0.0) {
    // Deep inside, nobody samples this texel for an outside pixel; near the edge, step outside.
    if (-d > 2.0 * u_texelWorld) return;
    vec2 e = vec2(u_texelWorld, 0.0);
    vec2 g = vec2(field(p + e.xy) - field(p - e.xy), field(p + e.yx) - field(p - e.yx));
    p += normalize(g + 1e-6) * (-d + 0.5 * u_texelWorld);
  }
  ${parts
    .map((part) =>
      lightLoop(
        part,
        `if (gi / 4 != u_group) continue;
    if (max(radiance.r, max(radiance.g, radiance.b)) < ${WEAK}) continue;
    shadow[gi - 4 * u_group] = shadowTransparency(p, center);`,
      ),
    )
    .join('\n  ')}
  outShadow = shadow;
}
`;
}

/**
 * Shading pass at lighting resolution: background and objects lit by ambient light and every light
 * (shadows from the shadow atlas), light penetration inside objects, antialiased edges, output
 * encoding and dithering.
 */
export function lightsFragmentShader(parts: readonly LightPart[]): string {
  return /* glsl */ `${common(parts)}
uniform sampler2D u_shadows;
uniform vec2 u_shadowRegion; // one light group's share of the shadow atlas (uv)
uniform float u_shadowHalfTexel; // half a shadow texel, in region uv
uniform float u_pixelSize;
uniform vec3 u_ambient;
uniform vec3 u_background;
uniform float u_backgroundOpacity;
uniform float u_penetration;
uniform bool u_encodeSrgb;
uniform bool u_dither;
out vec4 outColor;
${outputChunk}

float shadowOf(int gi, vec2 uv) {
  int group = gi / 4;
  float x = clamp(uv.x, u_shadowHalfTexel, 1.0 - u_shadowHalfTexel);
  return texture(u_shadows, vec2((x + float(group)) * u_shadowRegion.x, uv.y * u_shadowRegion.y))[gi - 4 * group];
}

void main() {
  vec2 p = (vUv - 0.5) * u_viewSize;
  float d = field(p);
  vec4 objectColor = texture(u_colorField, min(vUv * u_fieldUvScale, u_fieldUvClamp));
  // 1 inside, 0 outside, a ramp one output pixel wide across the edge.
  float coverage = clamp(0.5 - d / u_pixelSize, 0.0, 1.0);
  vec3 unshadowed = vec3(0.0);
  vec3 shadowed = vec3(0.0);
  ${parts
    .map((part) =>
      lightLoop(
        part,
        `unshadowed += radiance;
    // Inside objects light only penetrates; weak lights were not traced.
    bool skip = coverage >= 1.0 || max(radiance.r, max(radiance.g, radiance.b)) < ${WEAK};
    shadowed += skip ? radiance : radiance * shadowOf(gi, vUv);`,
      ),
    )
    .join('\n  ')}
  vec3 outside = u_background * (u_ambient + shadowed);
  vec3 inside = objectColor.rgb * (u_ambient + unshadowed) * u_penetration;
  float insideAlpha = coverage * objectColor.a;
  vec3 rgb = mix(outside, inside, insideAlpha);
  float alpha = mix(u_backgroundOpacity, 1.0, insideAlpha);
  outColor = sdfEncodeOutput(vec4(rgb, alpha));
}
`;
}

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
