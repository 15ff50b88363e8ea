import { GLSL3, NormalBlending, RawShaderMaterial, type Texture, Vector2 } from 'three';
import { blitFragmentShader, fullScreenVertexShader } from '../shaders/shading-glsl.js';

/** Upscaling copy of the used part of a low-resolution target, with output encoding and dithering. */
export class BlitMaterial extends RawShaderMaterial {
  private readonly u = {
    u_source: { value: null as Texture | null },
    u_uvScale: { value: new Vector2(1, 1) },
    u_encodeSrgb: { value: false },
    u_dither: { value: false },
  };

  constructor() {
    super({
      name: 'three-sdf2d.blit',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: blitFragmentShader,
      depthTest: false,
      depthWrite: false,
      transparent: true,
      blending: NormalBlending,
    });
    this.uniforms = this.u;
  }

  /** Copies `used` texels of `source` (whose full size is `size`). */
  setSource(source: Texture, used: Vector2, size: Vector2): void {
    this.u.u_source.value = source;
    this.u.u_uvScale.value.set(used.x / size.x, used.y / size.y);
  }
  set encodeSrgb(on: boolean) {
    this.u.u_encodeSrgb.value = on;
  }
  set dither(on: boolean) {
    this.u.u_dither.value = on;
  }
}
