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

function centerArgument(t: LightDescriptor, args: string[]): string {
  const index = t.layout.findIndex((p) => p.name === 'center');
  return args[index]!;
}

function lightLoop(t: LightDescriptor, maxCount: number): string {
  const arr = lightDataUniform(t);
  const { declarations, args } = unpackArguments(arr, t.layout);
  return `for (int i = 0; i < ${maxCount}; i++) {
    if (i >= ${lightCountUniform(t)}) break;
    int b = i * ${t.slots};
    ${declarations}
    vec3 radiance = light_${t.name}(p, ${args.join(', ')}) * ${arr}[b].x;
    unshadowed += radiance;
    // Lights too weak to see here skip the trace; inside objects light only penetrates.
    if (max(radiance.r, max(radiance.g, radiance.b)) < 0.002 || coverage >= 1.0) {
      shadowed += radiance;
      continue;
    }
    shadowed += radiance * shadowTransparency(p, ${centerArgument(t, args)});
  }`;
}

/**
 * The lighting pass: reads the memoised field, traces a soft shadow toward each light, shades
 * background and objects, antialiases edges and writes the output.
 */
export function lightsFragmentShader(
  types: ReadonlyArray<{ type: LightDescriptor; max: number }>,
  steps: number,
): string {
  const declarations = types
    .map(
      ({ type, max }) => `uniform vec4 ${lightDataUniform(type)}[${max * type.slots}];
uniform int ${lightCountUniform(type)};
${renameSnippet(type.glsl, 'light', type.name)}`,
    )
    .join('\n');
  return /* glsl */ `
precision highp float;
precision highp int;
#define SHADOW_TRACE_COUNT ${steps}
in vec2 vUv;
uniform sampler2D u_colorField;
uniform sampler2D u_distanceField;
uniform vec2 u_fieldUvScale; // used part of the (growing) field texture
uniform vec2 u_fieldUvClamp; // last texel centre of that part
uniform float u_fieldUnscale;
uniform float u_inverted;
uniform vec2 u_viewSize;
uniform float u_pixelSize;
uniform vec3 u_ambient;
uniform vec3 u_background;
uniform float u_backgroundOpacity;
uniform float u_penetration;
uniform bool u_encodeSrgb;
uniform bool u_dither;
out vec4 outColor;
${outputChunk}

float field(vec2 p) {
  vec2 uv = min((p / u_viewSize + 0.5) * u_fieldUvScale, u_fieldUvClamp);
  return u_inverted * u_fieldUnscale * texture(u_distanceField, uv).r;
}

// sdf-2d's heuristic: march toward the light; the farther the ray gets, the less shadow.
float shadowTransparency(vec2 p, vec2 lightCenter) {
  vec2 toLight = lightCenter - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 direction = toLight / lightDistance;
  float rayLength = 0.0;
  for (int j = 0; j < SHADOW_TRACE_COUNT; j++) {
    float d = field(p + direction * rayLength);
    // Early outs: reached the light (result saturates at 1) or stuck inside (ray stops growing).
    if (d <= 0.0) break;
    rayLength += d;
    if (rayLength >= lightDistance) return 1.0;
  }
  return min(1.0, pow(rayLength / lightDistance, 0.3));
}
${declarations}

void main() {
  vec2 p = (vUv - 0.5) * u_viewSize;
  float d = field(p);
  vec4 objectColor = texture(u_colorField, min(vUv * u_fieldUvScale, u_fieldUvClamp));
  // 1 inside, 0 outside, a ramp one output pixel wide across the edge.
  float coverage = clamp(0.5 - d / u_pixelSize, 0.0, 1.0);
  vec3 unshadowed = vec3(0.0);
  vec3 shadowed = vec3(0.0);
  ${types.map(({ type, max }) => lightLoop(type, max)).join('\n  ')}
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
