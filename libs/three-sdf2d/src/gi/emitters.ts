import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';
import type { Shape } from '../drawables/shape.js';

/** Texels per row of the emitter table (the shader finds entry k at (k % W, k / W)). */
export const EMITTER_TABLE_WIDTH = 256;

/**
 * The frame's emissive shapes: their radiance (emission × intensity, linear RGB) in a float
 * texture, one texel each. A shape's packed colour slot carries its 1-based entry in the opacity
 * component as `opacity + 4k` (palette colours: `−1 − 4k`), which the distance shader strips again, so
 * emission costs no extra uniform slot per object and nothing at all when GI is off.
 */
export class EmitterTable {
  texture: DataTexture;
  /** Entries written this frame. */
  count = 0;
  private data: Float32Array;

  constructor() {
    this.data = new Float32Array(EMITTER_TABLE_WIDTH * 4);
    this.texture = this.createTexture(1);
  }

  private createTexture(rows: number): DataTexture {
    const t = new DataTexture(this.data, EMITTER_TABLE_WIDTH, rows, RGBAFormat, FloatType);
    t.minFilter = NearestFilter;
    t.magFilter = NearestFilter;
    t.name = 'three-sdf2d.emitters';
    t.needsUpdate = true;
    return t;
  }

  /** Starts a frame: no emitters yet. */
  begin(): void {
    this.count = 0;
  }

  /** Adds `shape` if it emits; returns its 1-based entry, or 0 when it does not emit. */
  add(shape: Shape): number {
    const e = shape.emission;
    const k = shape.emissionIntensity;
    if (!(k > 0) || (e.r <= 0 && e.g <= 0 && e.b <= 0)) return 0;
    const i = this.count++;
    if ((i + 1) * 4 > this.data.length) {
      const grown = new Float32Array(this.data.length * 2);
      grown.set(this.data);
      this.data = grown;
    }
    this.data[i * 4] = Math.max(0, e.r * k);
    this.data[i * 4 + 1] = Math.max(0, e.g * k);
    this.data[i * 4 + 2] = Math.max(0, e.b * k);
    this.data[i * 4 + 3] = 1;
    return i + 1;
  }

  /** Uploads the frame's entries (re-creating the texture when it needs more rows). */
  end(): void {
    const rows = this.data.length / (EMITTER_TABLE_WIDTH * 4);
    if (rows !== this.texture.image.height) {
      this.texture.dispose();
      this.texture = this.createTexture(rows);
    } else this.texture.needsUpdate = true;
  }

  dispose(): void {
    this.texture.dispose();
  }
}

/** Stores emitter entry `k` (1-based, 0 = none) in a packed opacity (see {@link EmitterTable}). */
export function encodeEmitter(opacity: number, k: number): number {
  if (k <= 0) return opacity;
  return opacity < 0 ? opacity - 4 * k : opacity + 4 * k;
}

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
