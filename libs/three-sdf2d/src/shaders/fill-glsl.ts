import { fieldChunk } from './cascade-glsl.js';

/**
 * Light for the probes inside objects. The gather writes every outside probe's light with weight
 * 1 and every inside probe with weight 0 into a mipmapped target; its mip levels are then the
 * mean light of the outside probes over ever larger squares. An inside probe reads the level whose
 * squares reach past its depth: just inside a face, the light of the probes just outside that face;
 * deeper in, the light of all sides, blurred over the depth. Within one to three spacings of a
 * face the light just outside it along the normal takes over (the face's own side; small shapes
 * such as a lamp's disc are lit like their outside). Depth and the trilinear read both vary
 * smoothly, so objects are lit smoothly inside: taking the nearest edge's light instead drew
 * stripes across every object and an X where the nearest edge changes.
 */
export const fillFragmentShader = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
${fieldChunk}
uniform sampler2D u_outside; // gathered light × weight, weight in alpha (1 outside, 0 inside)
uniform float u_maxLod;
uniform sampler2D u_history; // last frame's light (temporal accumulation)
uniform float u_temporal; // its share; 0 without a history of this view
out vec4 outLight;

/** This frame's light blended with last frame's where the two are close (see giTemporal). */
vec4 accumulate(vec3 light) {
  if (u_temporal <= 0.0) return vec4(light, 1.0);
  vec3 previous = texelFetch(u_history, ivec2(gl_FragCoord.xy), 0).rgb;
  // Relative change: a moved or switched emitter changes its surroundings by far more than a
  // quarter and takes the new light at once; smaller changes are damped.
  float change = length(previous - light) / (max(length(previous), length(light)) + 1e-4);
  float keep = u_temporal * (1.0 - smoothstep(0.125, 0.25, change));
  return vec4(mix(light, previous, keep), 1.0);
}

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  vec4 own = texelFetch(u_outside, texel, 0);
  if (own.a > 0.5) {
    outLight = accumulate(own.rgb);
    return;
  }
  vec2 P = gridOrigin() + (floor(gl_FragCoord.xy) + 0.5) * u_spacing0;
  float depth = max(0.0, -field(P)) / u_spacing0; // in probe spacings
  vec2 uv = gl_FragCoord.xy / vec2(u_probes0);
  // Squares of 2^lod probes about the depth, and three larger ones at falling weights: a level
  // may not reach out of the object where its squares are aligned badly, the next ones do (all
  // premultiplied: each counts by its outside share). Every term varies smoothly, so no seams.
  float lod = log2(1.0 + 2.0 * depth);
  vec4 light = vec4(0.0);
  for (int k = 0; k < 4; k++)
    light += exp2(-float(k)) * textureLod(u_outside, uv, min(lod + float(k), u_maxLod));
  vec3 filled = light.a > 1e-4 ? light.rgb / light.a : vec3(0.0);
  // Within one to three spacings of a face, the face's own side dominates: the light just outside it
  // along the outward normal (the field's gradient), fading into the fill with depth.
  vec2 e = vec2(0.5 * u_spacing0, 0.0);
  vec2 g = vec2(field(P + e.xy) - field(P - e.xy), field(P + e.yx) - field(P - e.yx));
  float rim = 1.0 - smoothstep(1.0, 3.0, depth);
  if (rim > 0.0 && dot(g, g) > 1e-12) {
    vec2 q = P + normalize(g) * (depth + 1.5) * u_spacing0;
    vec4 edge = textureLod(u_outside, (q - gridOrigin()) / (u_spacing0 * vec2(u_probes0)), 0.0);
    if (edge.a > 1e-4) filled = mix(filled, edge.rgb / edge.a, rim);
  }
  outLight = accumulate(filled);
}
`;
