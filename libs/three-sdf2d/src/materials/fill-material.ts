import { GLSL3, RawShaderMaterial, type Texture } from 'three';
import type { FieldTextures } from '../frame.js';
import type { CascadeLayout } from '../gi/layout.js';
import { fillFragmentShader } from '../shaders/fill-glsl.js';
import { fullScreenVertexShader } from '../shaders/shading-glsl.js';
import { fieldUniforms, setFieldUniforms } from './gi-materials.js';

/** Fills the inside probes' light from the gathered outside light (see {@link fillFragmentShader}). */
export class FillMaterial extends RawShaderMaterial {
  private readonly u = {
    ...fieldUniforms(),
    u_outside: { value: null as Texture | null },
    u_maxLod: { value: 0 },
    u_history: { value: null as Texture | null },
    u_temporal: { value: 0 },
  };

  constructor() {
    super({
      name: 'three-sdf2d.gi.fill',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: fillFragmentShader,
      depthTest: false,
      depthWrite: false,
    });
    this.uniforms = this.u;
  }

  /** `history`: last frame's light, blended in at the share `temporal` (0: not at all). */
  setFrame(
    f: FieldTextures,
    layout: CascadeLayout,
    outside: Texture,
    history: Texture,
    temporal: number,
  ): void {
    setFieldUniforms(this.u, f, layout);
    this.u.u_outside.value = outside;
    this.u.u_history.value = history;
    this.u.u_temporal.value = temporal;
    this.u.u_maxLod.value = Math.floor(Math.log2(Math.max(layout.probesX, layout.probesY)));
  }
}
