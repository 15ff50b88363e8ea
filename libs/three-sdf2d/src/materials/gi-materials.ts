import { GLSL3, type IUniform, RawShaderMaterial, type Texture, Vector2 } from 'three';
import type { FieldTextures } from '../frame.js';
import type { CascadeLayout } from '../gi/layout.js';
import { cascadeFragmentShader, gatherFragmentShader } from '../shaders/cascade-glsl.js';
import { fullScreenVertexShader } from '../shaders/shading-glsl.js';
import { fieldReadUniforms, setFieldReadUniforms } from './field-uniforms.js';

/** Uniforms of the field reads the GI shaders share (see `fieldChunk`). */
export function fieldUniforms() {
  return {
    ...fieldReadUniforms(),
    u_viewSize: { value: new Vector2(1, 1) },
    u_probes0: { value: new Vector2(1, 1) },
    u_spacing0: { value: 1 },
  };
}

export type FieldUniforms = ReturnType<typeof fieldUniforms>;

export function setFieldUniforms(u: FieldUniforms, f: FieldTextures, layout: CascadeLayout): void {
  setFieldReadUniforms(u, f);
  u.u_viewSize.value.copy(f.viewSize);
  u.u_probes0.value.set(layout.probesX, layout.probesY);
  u.u_spacing0.value = layout.spacing0;
}

/** Everything a cascade draw reads besides the field. */
export interface CascadeInputs {
  readonly color: Texture;
  readonly emission: Texture;
  /** Last frame's gathered GI light (bounce). */
  readonly previous: Texture;
  /** The direct lights' shadowed sum, with the uv scale and clamp of its used part. */
  readonly light: Texture;
  readonly lightUvScale: Vector2;
  readonly lightUvClamp: Vector2;
  readonly bounce: number;
  readonly injection: number;
}

/** Ray march + merge of one cascade (see `cascadeFragmentShader`); steps and the bilinear fix are defines. */
export class CascadeMaterial extends RawShaderMaterial {
  private readonly u = {
    ...fieldUniforms(),
    u_colorField: { value: null as Texture | null },
    u_emissionField: { value: null as Texture | null },
    u_previous: { value: null as Texture | null },
    u_light: { value: null as Texture | null },
    u_lightUvScale: { value: new Vector2(1, 1) },
    u_lightUvClamp: { value: new Vector2(1, 1) },
    u_upper: { value: null as Texture | null } as IUniform<Texture | null>,
    u_hasUpper: { value: false },
    u_cascade: { value: 0 },
    u_interval0: { value: 1 },
    u_minStep: { value: 1 },
    u_hitEpsilon: { value: 0.5 },
    u_bounce: { value: 0 },
    u_inject: { value: 0 },
  };

  constructor() {
    super({
      name: 'three-sdf2d.gi.cascade',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: cascadeFragmentShader,
      depthTest: false,
      depthWrite: false,
    });
    this.uniforms = this.u;
    this.defines = { GI_STEPS: 16 };
  }

  /** Sphere-trace steps per ray (4–64). */
  set steps(steps: number) {
    const clamped = Math.round(Math.min(64, Math.max(4, Number.isFinite(steps) ? steps : 16)));
    if (clamped === this.defines['GI_STEPS']) return;
    this.defines['GI_STEPS'] = clamped;
    this.needsUpdate = true;
  }

  set bilinearFix(on: boolean) {
    if (on === 'GI_BILINEAR_FIX' in this.defines) return;
    if (on) this.defines['GI_BILINEAR_FIX'] = '';
    else delete this.defines['GI_BILINEAR_FIX'];
    this.needsUpdate = true;
  }

  /** Frame-constant inputs. */
  setFrame(f: FieldTextures, layout: CascadeLayout, inputs: CascadeInputs): void {
    const u = this.u;
    setFieldUniforms(u, f, layout);
    u.u_colorField.value = inputs.color;
    u.u_emissionField.value = inputs.emission;
    u.u_previous.value = inputs.previous;
    u.u_light.value = inputs.light;
    u.u_lightUvScale.value.copy(inputs.lightUvScale);
    u.u_lightUvClamp.value.copy(inputs.lightUvClamp);
    u.u_bounce.value = Math.max(0, inputs.bounce);
    u.u_inject.value = Math.max(0, inputs.injection);
    u.u_interval0.value = layout.interval0;
    const texel = Math.max(f.viewSize.x / f.used.x, f.viewSize.y / f.used.y);
    // Half a field texel: thin walls (≥ 2 texels) are never stepped over, and rays stop close
    // enough to a surface to read its own colour and emission.
    u.u_minStep.value = 0.5 * texel;
    u.u_hitEpsilon.value = 0.5 * texel;
  }

  /** Which cascade draws next, and the merged cascade above it (null for the top one). */
  setCascade(index: number, upper: Texture | null): void {
    this.u.u_cascade.value = index;
    this.u.u_upper.value = upper;
    this.u.u_hasUpper.value = upper !== null;
  }
}

/** Final gather of cascade 0 into the GI light texture (see `gatherFragmentShader`). */
export class GatherMaterial extends RawShaderMaterial {
  private readonly u = { ...fieldUniforms(), u_cascade0: { value: null as Texture | null } };

  constructor() {
    super({
      name: 'three-sdf2d.gi.gather',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: gatherFragmentShader,
      depthTest: false,
      depthWrite: false,
    });
    this.uniforms = this.u;
  }

  setFrame(f: FieldTextures, layout: CascadeLayout, cascade0: Texture): void {
    setFieldUniforms(this.u, f, layout);
    this.u.u_cascade0.value = cascade0;
  }
}
