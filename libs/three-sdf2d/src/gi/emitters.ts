import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';
import type { Shape } from '../drawables/shape.js';
import { EMITTER_TABLE_WIDTH } from '../shaders/emission-glsl.js';

export { EMITTER_TABLE_WIDTH };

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
