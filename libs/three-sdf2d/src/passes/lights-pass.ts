import {
  GLSL3,
  HalfFloatType,
  type IUniform,
  LinearFilter,
  NormalBlending,
  RawShaderMaterial,
  type Texture,
  UnsignedByteType,
  Vector2,
  Vector3,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import type { LightDescriptor } from '../lights/descriptor.js';
import {
  blitFragmentShader,
  fullScreenVertexShader,
  type LightPart,
  lightCountUniform,
  lightDataUniform,
  lightsFragmentShader,
  shadowFragmentShader,
} from '../shaders/lights-glsl.js';
import { compileMaterials } from './compile.js';
import { growTo } from './grow.js';

/**
 * Pass 2: lighting on the memoised field, in two steps.
 * - Light: every light's radiance with sdf-2d's soft-shadow trace, and without it (for light
 *   penetration), summed over all lights into two half-float attachments at `shadowScale` of the
 *   lighting resolution. The traces are most of a frame's cost and soft light survives half
 *   resolution well.
 * - Shading: full screen at lighting resolution; reads the field and the two sums (bilinear), so
 *   its cost does not depend on the number of lights.
 *
 * Below output resolution shading renders into a growing half-float target and is upscaled by a
 * blit (which also encodes and dithers).
 */
export class LightsPass {
  /** Uniforms of the light (shadow-trace) shader. */
  readonly lightUniforms: Record<string, IUniform> = {
    u_colorField: { value: null as Texture | null },
    u_distanceField: { value: null as Texture | null },
    u_fieldUvScale: { value: new Vector2(1, 1) },
    u_fieldUvClamp: { value: new Vector2(1, 1) },
    u_fieldUnscale: { value: 1 },
    u_inverted: { value: 1 },
    u_viewSize: { value: new Vector2(1, 1) },
    u_texelWorld: { value: 1 },
    u_fieldUsed: { value: new Vector2(1, 1) },
    u_worldToFieldTexel: { value: new Vector2(1, 1) },
    u_nearestSlack: { value: 1 },
    u_crossStep: { value: 4 },
  };
  /** Uniforms of the shading shader (field ones shared by reference with {@link lightUniforms}). */
  readonly uniforms: Record<string, IUniform>;
  /** Σ radiance × shadow transparency (0) and Σ radiance (1), half float (or companded bytes). */
  readonly lightTarget: WebGLRenderTarget;
  readonly lowResolution: WebGLRenderTarget;
  readonly used = new Vector2(1, 1);
  readonly lightUsed = new Vector2(1, 1);
  readonly maxCounts: number[];
  private lightMaterial: RawShaderMaterial;
  private readonly uvScale = new Vector2(1, 1);
  private material: RawShaderMaterial;
  private readonly blit: RawShaderMaterial;
  private readonly quad = new FullScreenQuad();
  private drawCount = 0;
  private steps = 0;
  private occluderNearestLight = false;

  constructor(
    readonly types: readonly LightDescriptor[],
    maxUniformVectors: number,
    steps: number,
    /** 8-bit targets with companded values (no float render targets). */
    private readonly byteField = false,
  ) {
    const storage = byteField ? UnsignedByteType : HalfFloatType;
    // Share the uniform budget between light types.
    const budget = Math.max(16, maxUniformVectors - 32);
    const slots = types.reduce((s, t) => s + t.slots, 0);
    this.maxCounts = types.map((t) =>
      Math.max(1, Math.min(t.maxCount, Math.floor(budget / Math.max(1, slots)))),
    );
    types.forEach((t, i) => {
      this.lightUniforms[lightDataUniform(t)] = {
        value: new Float32Array(this.maxCounts[i]! * t.slots * 4),
      };
      this.lightUniforms[lightCountUniform(t)] = { value: 0 };
    });
    this.lightTarget = new WebGLRenderTarget(1, 1, {
      count: 2,
      depthBuffer: false,
      type: storage,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.lightTarget.textures[0]!.name = 'three-sdf2d.shadowed';
    this.lightTarget.textures[1]!.name = 'three-sdf2d.unshadowed';
    const l = this.lightUniforms;
    this.uniforms = {
      u_colorField: l['u_colorField']!,
      u_distanceField: l['u_distanceField']!,
      u_fieldUvScale: l['u_fieldUvScale']!,
      u_fieldUvClamp: l['u_fieldUvClamp']!,
      u_fieldUnscale: l['u_fieldUnscale']!,
      u_inverted: l['u_inverted']!,
      u_shadowed: { value: this.lightTarget.textures[0] },
      u_unshadowed: { value: this.lightTarget.textures[1] },
      u_lightUvScale: { value: new Vector2(1, 1) },
      u_lightUvClamp: { value: new Vector2(1, 1) },
      u_pixelSize: { value: 1 },
      u_ambient: { value: new Vector3() },
      u_background: { value: new Vector3(1, 1, 1) },
      u_backgroundOpacity: { value: 1 },
      u_penetration: { value: 0.75 },
      u_encodeSrgb: { value: false },
      u_dither: { value: false },
    };
    this.material = new RawShaderMaterial({
      name: 'three-sdf2d.shading',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: lightsFragmentShader(byteField),
      uniforms: this.uniforms,
      depthTest: false,
      depthWrite: false,
      transparent: true,
      blending: NormalBlending,
    });
    this.lightMaterial = this.createLightMaterial(steps);
    this.blit = new RawShaderMaterial({
      name: 'three-sdf2d.blit',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: blitFragmentShader,
      uniforms: {
        u_source: { value: null },
        u_uvScale: { value: this.uvScale },
        u_encodeSrgb: this.uniforms['u_encodeSrgb']!,
        u_dither: this.uniforms['u_dither']!,
      },
      depthTest: false,
      depthWrite: false,
      transparent: true,
      blending: NormalBlending,
    });
    this.lowResolution = new WebGLRenderTarget(1, 1, {
      depthBuffer: false,
      type: storage,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.lowResolution.texture.name = 'three-sdf2d.lights';
  }

  /** Compiles the light, shading and blit programs (in parallel where the browser can). */
  compile(renderer: WebGLRenderer): Promise<unknown> {
    return compileMaterials(renderer, [this.material, this.blit, this.lightMaterial], null);
  }

  /** Rebuilds the light shader when the step count or the occluder rule changes (defines). */
  setShadowTrace(steps: number, occluderNearestLight: boolean): void {
    const clamped = Math.round(Math.min(32, Math.max(1, steps)));
    if (clamped === this.steps && occluderNearestLight === this.occluderNearestLight) return;
    this.lightMaterial.dispose();
    this.occluderNearestLight = occluderNearestLight;
    this.lightMaterial = this.createLightMaterial(clamped);
  }

  /**
   * Points both shaders at the memoised field: `used` texels of `size`, covering `viewSize`
   * world units.
   */
  setField(color: Texture, distance: Texture, used: Vector2, size: Vector2, viewSize: Vector2): void {
    const l = this.lightUniforms;
    l['u_colorField']!.value = color;
    l['u_distanceField']!.value = distance;
    (l['u_fieldUvScale']!.value as Vector2).set(used.x / size.x, used.y / size.y);
    (l['u_fieldUvClamp']!.value as Vector2).set((used.x - 0.5) / size.x, (used.y - 0.5) / size.y);
    (l['u_fieldUsed']!.value as Vector2).copy(used);
    (l['u_worldToFieldTexel']!.value as Vector2).set(used.x / viewSize.x, used.y / viewSize.y);
    l['u_nearestSlack']!.value = 0.5 * Math.hypot(viewSize.x / used.x, viewSize.y / used.y);
    // Three texels: exits overshoot by little, and crossing an object takes a few steps.
    l['u_crossStep']!.value = 6 * (l['u_nearestSlack']!.value as number);
  }

  /** Sums the light of every uploaded light into the light target at `width × height` texels. */
  drawLight(renderer: WebGLRenderer, width: number, height: number, viewWidth: number): void {
    const target = this.lightTarget;
    growTo(target, this.lightUsed, width, height);
    const used = this.lightUsed;
    this.lightUniforms['u_texelWorld']!.value = viewWidth / used.x;
    (this.uniforms['u_lightUvScale']!.value as Vector2).set(used.x / target.width, used.y / target.height);
    (this.uniforms['u_lightUvClamp']!.value as Vector2).set(
      (used.x - 0.5) / target.width,
      (used.y - 0.5) / target.height,
    );
    renderer.setRenderTarget(target);
    this.draw(renderer, this.lightMaterial);
  }

  /** Grows the low-resolution target and sets its viewport. */
  resizeLowResolution(width: number, height: number): void {
    growTo(this.lowResolution, this.used, width, height);
  }

  /** Draws the shading into the currently bound target/viewport. */
  drawLights(renderer: WebGLRenderer): void {
    this.draw(renderer, this.material);
  }

  /** Upscales the low-resolution result into the currently bound target. */
  drawBlit(renderer: WebGLRenderer): void {
    this.blit.uniforms['u_source']!.value = this.lowResolution.texture;
    this.uvScale.set(this.used.x / this.lowResolution.width, this.used.y / this.lowResolution.height);
    this.draw(renderer, this.blit);
  }

  get draws(): number {
    return this.drawCount;
  }
  resetDraws(): void {
    this.drawCount = 0;
  }

  private draw(renderer: WebGLRenderer, material: RawShaderMaterial): void {
    this.quad.material = material;
    material.uniformsNeedUpdate = true;
    this.quad.render(renderer);
    this.drawCount++;
  }

  private get parts(): LightPart[] {
    return this.types.map((type, i) => ({ type, max: this.maxCounts[i]! }));
  }

  private createLightMaterial(steps: number): RawShaderMaterial {
    this.steps = steps;
    return new RawShaderMaterial({
      name: 'three-sdf2d.light',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: shadowFragmentShader(this.parts, steps, this.byteField, this.occluderNearestLight),
      uniforms: this.lightUniforms,
      depthTest: false,
      depthWrite: false,
    });
  }

  dispose(): void {
    this.material.dispose();
    this.lightMaterial.dispose();
    this.lightTarget.dispose();
    this.blit.dispose();
    this.lowResolution.dispose();
    this.quad.dispose();
  }
}
