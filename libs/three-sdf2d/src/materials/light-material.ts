import { GLSL3, RawShaderMaterial, type Texture, Vector2 } from 'three';
import type { FieldTextures } from '../frame.js';
import type { LightDescriptor } from '../lights/descriptor.js';
import type { LightBuffer } from '../lights/light-buffer.js';
import { lightFragmentShader } from '../shaders/light-sums-glsl.js';
import { fullScreenVertexShader } from '../shaders/shading-glsl.js';
import { fieldReadUniforms, setFieldReadUniforms } from './field-uniforms.js';

/** Options of {@link LightMaterial}. */
export interface LightMaterialParameters {
  /** Light types, in the order of their type index in the light data. */
  readonly types: readonly LightDescriptor[];
  /** 8-bit targets with companded values (no float render targets). @defaultValue false */
  readonly byteField?: boolean;
  /** Indices of the types this program handles (a frame's lights must use no other). @defaultValue all */
  readonly present?: readonly number[];
}

/**
 * Sums every light's radiance, shadowed and unshadowed, into two attachments (see
 * `lightFragmentShader`). Owns its uniforms; the shadow step count and occluder rule are defines.
 */
export class LightMaterial extends RawShaderMaterial {
  private readonly u = {
    ...fieldReadUniforms(),
    u_viewSize: { value: new Vector2(1, 1) },
    u_texelWorld: { value: 1 },
    u_fieldUsed: { value: new Vector2(1, 1) },
    u_worldToFieldTexel: { value: new Vector2(1, 1) },
    u_nearestSlack: { value: 1 },
    u_crossStep: { value: 4 },
    u_fieldClamp: { value: 1 },
    u_lightData: { value: null as Texture | null },
    u_lightList: { value: null as Texture | null },
    u_lightTiles: { value: null as Texture | null },
    u_lightGrid: { value: 1 },
    u_heightField: { value: null as Texture | null },
  };

  constructor({ types, byteField = false, present }: LightMaterialParameters) {
    super({
      name: 'three-sdf2d.light',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      depthTest: false,
      depthWrite: false,
    });
    this.fragmentShader = lightFragmentShader(types, byteField, present);
    this.uniforms = this.u;
    this.defines = { SHADOW_TRACE_COUNT: 16 };
  }

  /** Sphere-trace steps per light (1–32). */
  get shadowSteps(): number {
    return this.defines['SHADOW_TRACE_COUNT'] as number;
  }
  set shadowSteps(steps: number) {
    const clamped = Math.round(Math.min(32, Math.max(1, steps)));
    if (clamped === this.shadowSteps) return;
    this.defines['SHADOW_TRACE_COUNT'] = clamped;
    this.needsUpdate = true;
  }

  /** Rays cross occluders and the one nearest the light decides (no second shadows). */
  get occluderNearestLight(): boolean {
    return 'OCCLUDER_NEAREST_LIGHT' in this.defines;
  }
  set occluderNearestLight(on: boolean) {
    if (on === this.occluderNearestLight) return;
    if (on) this.defines['OCCLUDER_NEAREST_LIGHT'] = '';
    else delete this.defines['OCCLUDER_NEAREST_LIGHT'];
    this.needsUpdate = true;
  }

  /** Points the trace at the memoised field. */
  setField(f: FieldTextures): void {
    const u = this.u;
    setFieldReadUniforms(u, f);
    u.u_viewSize.value.copy(f.viewSize);
    u.u_fieldUsed.value.copy(f.used);
    u.u_fieldClamp.value = f.clampDistance;
    u.u_worldToFieldTexel.value.set(f.used.x / f.viewSize.x, f.used.y / f.viewSize.y);
    u.u_nearestSlack.value = 0.5 * Math.hypot(f.viewSize.x / f.used.x, f.viewSize.y / f.used.y);
    // Three texels: exits overshoot by little, and crossing an object takes a few steps.
    u.u_crossStep.value = 6 * u.u_nearestSlack.value;
    u.u_heightField.value = f.relief;
    // A define, so scenes without finite-height shapes trace exactly as before (no height reads).
    if (f.hasHeights !== 'OCCLUDER_HEIGHTS' in this.defines) {
      if (f.hasHeights) this.defines['OCCLUDER_HEIGHTS'] = '';
      else delete this.defines['OCCLUDER_HEIGHTS'];
      this.needsUpdate = true;
    }
  }

  /** The frame's light data and per-tile lists. */
  setLights(buffer: LightBuffer): void {
    this.u.u_lightData.value = buffer.data;
    this.u.u_lightList.value = buffer.list;
    this.u.u_lightTiles.value = buffer.tiles;
    this.u.u_lightGrid.value = buffer.tiling.grid;
  }

  /** World size of one light texel (how far inside-edge texels move out). */
  set texelWorld(size: number) {
    this.u.u_texelWorld.value = size;
  }
}
