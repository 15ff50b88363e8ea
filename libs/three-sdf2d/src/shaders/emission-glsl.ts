// GLSL of GI emission: the emitter entry carried in a packed colour, and the RGBM attachment codec.

/** Texels per row of the emitter table (the shader finds entry k at (k % W, k / W)). */
export const EMITTER_TABLE_WIDTH = 256;

/** GLSL of the distance shader's emission: strips and decodes the entry carried in the alpha. */
export const emitterGlsl = /* glsl */ `
uniform highp sampler2D u_emitters;
float sdfEmitterOf(vec4 c) { return (c.y > 3.5 || c.y < -4.5) ? floor(abs(c.y) / 4.0) : 0.0; }
vec4 sdfStripEmitter(vec4 c) { float k = sdfEmitterOf(c); c.y -= sign(c.y) * 4.0 * k; return c; }
vec3 sdfEmission(float k) {
  if (k < 0.5) return vec3(0.0);
  int i = int(k) - 1;
  return texelFetch(u_emitters, ivec2(i % ${EMITTER_TABLE_WIDTH}, i / ${EMITTER_TABLE_WIDTH}), 0).rgb;
}
`;

/**
 * GLSL of the emission attachment's 8-bit encoding (RGBM): the colour over a multiplier M ≥ its
 * largest channel, and M log-encoded in alpha (0: no emission, up to 1023). M is rounded up to
 * its stored value before the colour is divided by it, so only the colour's 8-bit rounding is lost
 * (≤ 0.2 % of the largest channel). RGBA8 instead of RGBA16F: software rasterisers spend much of
 * the distance pass converting a half-float attachment (about +40 % there).
 */
export const emissionCodecGlsl = /* glsl */ `
const float SDF_EMISSION_LOG_MAX = 10.0; // log2(1 + largest M)
vec4 sdfEncodeEmission(vec3 e) {
  float m = max(e.r, max(e.g, e.b));
  if (!(m > 0.0)) return vec4(0.0);
  float a = ceil(min(log2(1.0 + m) / SDF_EMISSION_LOG_MAX, 1.0) * 255.0) / 255.0;
  float stored = exp2(a * SDF_EMISSION_LOG_MAX) - 1.0;
  return vec4(min(e / stored, 1.0), a);
}
vec3 sdfDecodeEmission(vec4 c) { return c.rgb * (exp2(c.a * SDF_EMISSION_LOG_MAX) - 1.0); }
`;
