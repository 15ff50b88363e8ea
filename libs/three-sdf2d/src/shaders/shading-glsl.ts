import { emissionCodecGlsl } from './emission-glsl.js';
import { outputChunk } from './pack-glsl.js';

export const fullScreenVertexShader = /* glsl */ `
precision highp float;
in vec3 position;
out vec2 vUv;
void main() {
  vUv = position.xy * 0.5 + 0.5;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
`;

/**
 * Decoding of the stored field (world units, sign flipped for inverted worlds) and encoding of the
 * light sums: scaled for float targets; companded for 8-bit ones, where the field is stored as
 * d / (|d| + K) with K = u_fieldUnscale (clamp / 8) and light sums x as sqrt(x / (1 + x)).
 */
export function storageChunk(byteField: boolean): string {
  return byteField
    ? `float sdfDecodeMagnitude(float raw) { float t = 2.0 * raw - 1.0; return u_fieldUnscale * t / max(1.0 - abs(t), 1e-3); }
float sdfDecodeField(float raw) { return u_inverted * sdfDecodeMagnitude(raw); }
vec4 sdfEncodeLight(vec3 x) { return vec4(sqrt(x / (1.0 + x)), 1.0); }
vec3 sdfDecodeLight(vec4 e) { vec3 y = e.rgb * e.rgb; return y / max(1.0 - y, 1e-3); }`
    : `float sdfDecodeMagnitude(float raw) { return u_fieldUnscale * raw; }
float sdfDecodeField(float raw) { return u_inverted * sdfDecodeMagnitude(raw); }
vec4 sdfEncodeLight(vec3 x) { return vec4(x, 1.0); }
vec3 sdfDecodeLight(vec4 e) { return e.rgb; }`;
}

/**
 * Shading pass at lighting resolution: background and objects lit by ambient light and the light
 * pass's sums (upsampled bilinearly), light penetration inside objects, antialiased edges, output
 * encoding and dithering. Its cost does not depend on the number of lights, except inside shapes
 * with a relief (`relief`: the chunk of relief-glsl.ts, compiled under RELIEF).
 */
export const shadingFragmentShader = (byteField = false, relief = '') => /* glsl */ `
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
#ifdef HEMISPHERE
uniform vec3 u_sky;
uniform vec3 u_ground;
uniform vec2 u_fieldTexel; // one field texel in uv
uniform float u_fieldClamp; // the field is clamped to ±this: no gradient deeper inside
#endif
uniform vec3 u_background;
uniform float u_backgroundOpacity;
uniform float u_penetration;
uniform bool u_encodeSrgb;
uniform bool u_dither;
#ifdef GI
uniform sampler2D u_gi; // gathered GI light (gi/gi-pass.ts)
uniform vec2 u_giUvScale;
uniform float u_giIntensity;
uniform sampler2D u_emissionField; // RGBM, see emissionCodecGlsl
${emissionCodecGlsl}
#endif
out vec4 outColor;
${outputChunk}
${storageChunk(byteField)}
${relief}

void main() {
  vec2 fieldUv = min(vUv * u_fieldUvScale, u_fieldUvClamp);
  float d = sdfDecodeField(texture(u_distanceField, fieldUv).r);
  vec4 objectColor = texture(u_colorField, fieldUv);
  vec2 lightUv = min(vUv * u_lightUvScale, u_lightUvClamp);
  vec3 shadowed = sdfDecodeLight(texture(u_shadowed, lightUv));
  vec3 unshadowed = sdfDecodeLight(texture(u_unshadowed, lightUv));
#ifdef GI
  // GI light adds to the direct lights' (it has its own shadows: the cascades are occluded).
  vec3 gi = u_giIntensity * texture(u_gi, vUv * u_giUvScale).rgb;
  shadowed += gi;
#endif
  // 1 inside, 0 outside, a ramp one output pixel wide across the edge.
  float coverage = clamp(0.5 - d / u_pixelSize, 0.0, 1.0);
  vec3 outside = u_background * (u_ambient + shadowed);
  vec3 insideAmbient = u_ambient;
  vec3 reliefNormal = vec3(0.0, 0.0, 1.0);
  float reliefWeight = 0.0;
#ifdef RELIEF
  // Inside a relief shape its N·L shading replaces the flat light sum (weight: 1 for relief shapes,
  // blended across the border with a flat neighbour).
  reliefWeight = texture(u_reliefField, fieldUv).g;
  if (reliefWeight > 0.0 && coverage * objectColor.a > 0.0) {
    reliefNormal = sdfReliefNormal(fieldUv);
    unshadowed = mix(unshadowed, sdfReliefLight((vUv - 0.5) * u_viewSize, reliefNormal), reliefWeight);
  }
#endif
#ifdef GI
  unshadowed += gi; // after the relief's own N·L light, which replaces the flat direct sum
#endif
#ifdef HEMISPHERE
  // Hemisphere ambient inside objects: sky above, ground below, by the field's outward normal
  // (its gradient). The field is clamped, so the normal fades to the mean toward the clamp depth
  // (no seam where the gradient vanishes): a rim of sky and ground light.
  vec2 e = vec2(u_fieldTexel.x, 0.0);
  vec2 f = vec2(0.0, u_fieldTexel.y);
  vec2 g = vec2(
    sdfDecodeField(texture(u_distanceField, min(fieldUv + e, u_fieldUvClamp)).r) - sdfDecodeField(texture(u_distanceField, max(fieldUv - e, vec2(0.0))).r),
    sdfDecodeField(texture(u_distanceField, min(fieldUv + f, u_fieldUvClamp)).r) - sdfDecodeField(texture(u_distanceField, max(fieldUv - f, vec2(0.0))).r));
  float up = dot(g, g) > 1e-12 ? normalize(g).y : 0.0;
  up *= 1.0 - smoothstep(0.0, 0.9 * u_fieldClamp, -d);
  up = mix(up, reliefNormal.y, reliefWeight); // a relief's own normal, where it has one
  insideAmbient = mix(u_ground, u_sky, 0.5 + 0.5 * up);
#endif
  vec3 inside = objectColor.rgb * (insideAmbient + unshadowed) * u_penetration;
  float insideAlpha = coverage * objectColor.a;
#ifdef GI
  // Emission shows inside objects only: the background skips the read.
  if (insideAlpha > 0.0) inside += sdfDecodeEmission(texture(u_emissionField, fieldUv));
#endif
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
