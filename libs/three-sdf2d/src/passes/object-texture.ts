import { DataTexture, FloatType, NearestFilter, RGBAFormat, type WebGLRenderer } from 'three';
import { OBJECT_TEXTURE_WIDTH } from '../shaders/distance-glsl.js';

const ROW_FLOATS = OBJECT_TEXTURE_WIDTH * 4;

/**
 * Every tile's object block of a frame, in one RGBA32F texture the instanced tile draws read by
 * texel index (`OBJECT_TEXTURE_WIDTH` texels a row). Writers fill {@link data} from texel 0 on each
 * frame; {@link upload} sends only the rows that differ from what the GPU already holds, so a
 * static scene uploads nothing. It only grows.
 */
export class ObjectTexture {
  texture: DataTexture;
  /** The frame's blocks as written (RGBA floats, whole rows). */
  data: Float32Array;
  /** Texels written this frame. */
  used = 0;
  /** Bytes the last {@link upload} sent. */
  uploadedBytes = 0;
  /** What the GPU holds (compared row by row with {@link data}). */
  private held: Float32Array;
  private fresh = true;

  constructor(rows = 4) {
    this.data = new Float32Array(rows * ROW_FLOATS);
    this.held = new Float32Array(rows * ROW_FLOATS);
    this.texture = this.create();
  }

  /** Starts a frame's writes. */
  begin(): void {
    this.used = 0;
  }

  /** Reserves `texels` and returns the first one's index (the data may grow: read `data` after). */
  reserve(texels: number): number {
    const at = this.used;
    this.used += texels;
    if (this.used * 4 > this.data.length) this.grow(this.used);
    return at;
  }

  /** Uploads the rows written this frame that the GPU does not hold yet. */
  upload(renderer: WebGLRenderer): void {
    const rows = Math.ceil(this.used / OBJECT_TEXTURE_WIDTH);
    if (this.fresh) {
      // First use (or after growing): three uploads the whole texture.
      this.fresh = false;
      this.texture.needsUpdate = true;
      renderer.initTexture(this.texture);
      this.held.set(this.data);
      this.uploadedBytes = this.data.byteLength;
      return;
    }
    let first = -1;
    let last = -1;
    const data = this.data;
    const held = this.held;
    for (let r = 0; r < rows; r++) {
      const end = Math.min((r + 1) * ROW_FLOATS, this.used * 4);
      for (let f = r * ROW_FLOATS; f < end; f++) {
        if (data[f] !== held[f]) {
          if (first < 0) first = r;
          last = r;
          break;
        }
      }
    }
    this.uploadedBytes = 0;
    if (first < 0) return;
    const from = first * ROW_FLOATS;
    const to = (last + 1) * ROW_FLOATS;
    held.set(data.subarray(from, to), from);
    const gl = renderer.getContext() as WebGL2RenderingContext;
    const handle = (renderer.properties.get(this.texture) as { __webglTexture?: WebGLTexture })
      .__webglTexture;
    if (!handle) return;
    renderer.state.bindTexture(gl.TEXTURE_2D, handle);
    // three sets these on each of its own uploads; a user's image texture may have left flipY on.
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    gl.texSubImage2D(
      gl.TEXTURE_2D,
      0,
      0,
      first,
      OBJECT_TEXTURE_WIDTH,
      last + 1 - first,
      gl.RGBA,
      gl.FLOAT,
      data,
      from,
    );
    this.uploadedBytes = (to - from) * 4;
  }

  dispose(): void {
    this.texture.dispose();
  }

  private create(): DataTexture {
    const rows = this.data.length / ROW_FLOATS;
    const texture = new DataTexture(this.data, OBJECT_TEXTURE_WIDTH, rows, RGBAFormat, FloatType);
    texture.minFilter = NearestFilter;
    texture.magFilter = NearestFilter;
    texture.generateMipmaps = false;
    texture.name = 'three-sdf2d.objects';
    return texture;
  }

  private grow(texels: number): void {
    let rows = this.data.length / ROW_FLOATS;
    while (rows * OBJECT_TEXTURE_WIDTH < texels) rows *= 2;
    const data = new Float32Array(rows * ROW_FLOATS);
    data.set(this.data);
    this.data = data;
    this.held = new Float32Array(rows * ROW_FLOATS);
    this.texture.dispose();
    this.texture = this.create();
    this.fresh = true;
  }
}
