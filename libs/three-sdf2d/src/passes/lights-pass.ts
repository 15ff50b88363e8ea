import {
  GLSL3,
  HalfFloatType,
  type IUniform,
  LinearFilter,
  Mesh,
  NormalBlending,
  RawShaderMaterial,
  Scene,
  type Texture,
  Vector2,
  Vector3,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import type { LightDescriptor } from '../lights/descriptor.js';
import {
  blitFragmentShader,
  fullScreenVertexShader,
  type LightPart,
  lightBaseUniform,
  lightCountUniform,
  lightDataUniform,
  lightsFragmentShader,
  shadowFragmentShader,
} from '../shaders/lights-glsl.js';
import { QuadDrawer } from './quad.js';

/**
 * Pass 2: lighting on the memoised field, in two steps. Shadows: sdf-2d's soft shadow trace, four
 * lights per draw, at `shadowScale` of the lighting resolution into an atlas (the expensive part,
 * and shadows are soft, so fewer texels suffice). Shading: full screen at lighting resolution,
 * sampling the atlas bilinearly. Below output resolution it renders into a growing half-float
 * target and is upscaled by a blit (which also encodes and dithers).
 */
export class LightsPass {
  readonly uniforms: Record<string, IUniform> = {
    u_colorField: { value: null as Texture | null },
    u_distanceField: { value: null as Texture | null },
    u_fieldUvScale: { value: new Vector2(1, 1) },
    u_fieldUvClamp: { value: new Vector2(1, 1) },
    u_fieldUnscale: { value: 1 },
    u_inverted: { value: 1 },
    u_viewSize: { value: new Vector2(1, 1) },
    u_pixelSize: { value: 1 },
    u_ambient: { value: new Vector3() },
    u_background: { value: new Vector3(1, 1, 1) },
    u_backgroundOpacity: { value: 1 },
    u_penetration: { value: 0.75 },
    u_encodeSrgb: { value: false },
    u_dither: { value: false },
    u_shadows: { value: null as Texture | null },
    u_shadowRegion: { value: new Vector2(1, 1) },
    u_shadowHalfTexel: { value: 0.5 },
  };
  readonly shadowUniforms = { u_group: { value: 0 }, u_texelWorld: { value: 1 } };
  readonly shadowAtlas: WebGLRenderTarget;
  private shadowMaterial: RawShaderMaterial;
  readonly lowResolution: WebGLRenderTarget;
  readonly used = new Vector2(1, 1);
  readonly maxCounts: number[];
  private readonly uvScale = new Vector2(1, 1);
  private material: RawShaderMaterial;
  private readonly blit: RawShaderMaterial;
  private readonly quad: QuadDrawer;
  private steps = 0;

  constructor(
    readonly types: readonly LightDescriptor[],
    maxUniformVectors: number,
    steps: number,
  ) {
    // Share the uniform budget between light types.
    const budget = Math.max(16, maxUniformVectors - 32);
    const slots = types.reduce((s, t) => s + t.slots, 0);
    this.maxCounts = types.map((t) =>
      Math.max(1, Math.min(t.maxCount, Math.floor(budget / Math.max(1, slots)))),
    );
    types.forEach((t, i) => {
      this.uniforms[lightDataUniform(t)] = { value: new Float32Array(this.maxCounts[i]! * t.slots * 4) };
      this.uniforms[lightCountUniform(t)] = { value: 0 };
      this.uniforms[lightBaseUniform(t)] = { value: 0 };
    });
    this.material = this.createMaterial();
    this.shadowMaterial = this.createShadowMaterial(steps);
    this.shadowAtlas = new WebGLRenderTarget(1, 1, {
      depthBuffer: false,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.shadowAtlas.texture.name = 'three-sdf2d.shadows';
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
      type: HalfFloatType,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.lowResolution.texture.name = 'three-sdf2d.lights';
    this.quad = new QuadDrawer(this.material);
  }

  get camera() {
    return this.quad.camera;
  }

  /** A scene holding the lighting and blit materials, for `renderer.compileAsync`. */
  compileScene(): Scene {
    const scene = new Scene();
    for (const m of [this.material, this.blit, this.shadowMaterial]) {
      const mesh = new Mesh(this.quad.geometry, m);
      mesh.frustumCulled = false;
      scene.add(mesh);
    }
    return scene;
  }

  /** Rebuilds the shadow shader when the step count changes (a define). */
  setShadowTraceCount(steps: number): void {
    const clamped = Math.round(Math.min(32, Math.max(1, steps)));
    if (clamped === this.steps) return;
    this.shadowMaterial.dispose();
    this.shadowMaterial = this.createShadowMaterial(clamped);
  }

  /**
   * Traces shadows of `lightCount` lights into the atlas at `width × height` texels per group of
   * four lights. Leaves the atlas bound.
   */
  drawShadows(
    renderer: WebGLRenderer,
    lightCount: number,
    width: number,
    height: number,
    viewWidth: number,
  ): void {
    const w = Math.max(1, Math.round(width));
    const h = Math.max(1, Math.round(height));
    const groups = Math.max(1, Math.ceil(lightCount / 4));
    const atlas = this.shadowAtlas;
    if (w * groups > atlas.width || h > atlas.height) {
      atlas.setSize(Math.max(w * groups, atlas.width), Math.max(h, atlas.height));
    }
    this.shadowUniforms.u_texelWorld.value = viewWidth / w;
    (this.uniforms['u_shadows'] as IUniform<Texture>).value = atlas.texture;
    (this.uniforms['u_shadowRegion']!.value as Vector2).set(w / atlas.width, h / atlas.height);
    this.uniforms['u_shadowHalfTexel']!.value = 0.5 / w;
    if (lightCount === 0) return;
    for (let g = 0; g < groups; g++) {
      atlas.viewport.set(g * w, 0, w, h);
      atlas.scissor.set(g * w, 0, w, h);
      renderer.setRenderTarget(atlas);
      this.shadowUniforms.u_group.value = g;
      this.quad.draw(renderer, this.shadowMaterial);
    }
  }

  /** Grows the low-resolution target and sets its viewport. */
  resizeLowResolution(width: number, height: number): void {
    const w = Math.max(1, Math.round(width));
    const h = Math.max(1, Math.round(height));
    const t = this.lowResolution;
    if (w > t.width || h > t.height) t.setSize(Math.max(w, t.width), Math.max(h, t.height));
    this.used.set(w, h);
    t.viewport.set(0, 0, w, h);
    t.scissor.set(0, 0, w, h);
  }

  /** Draws the lighting into the currently bound target/viewport. */
  drawLights(renderer: WebGLRenderer): void {
    this.quad.draw(renderer, this.material);
  }

  /** Upscales the low-resolution result into the currently bound target. */
  drawBlit(renderer: WebGLRenderer): void {
    this.blit.uniforms['u_source']!.value = this.lowResolution.texture;
    this.uvScale.set(this.used.x / this.lowResolution.width, this.used.y / this.lowResolution.height);
    this.quad.draw(renderer, this.blit);
  }

  get draws(): number {
    return this.quad.draws;
  }
  resetDraws(): void {
    this.quad.draws = 0;
  }

  private get parts(): LightPart[] {
    return this.types.map((type, i) => ({ type, max: this.maxCounts[i]! }));
  }

  private createShadowMaterial(steps: number): RawShaderMaterial {
    this.steps = steps;
    return new RawShaderMaterial({
      name: 'three-sdf2d.shadows',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: shadowFragmentShader(this.parts, steps),
      uniforms: { ...this.uniforms, ...this.shadowUniforms },
      depthTest: false,
      depthWrite: false,
    });
  }

  private createMaterial(): RawShaderMaterial {
    return new RawShaderMaterial({
      name: 'three-sdf2d.lights',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: lightsFragmentShader(this.parts),
      uniforms: this.uniforms,
      depthTest: false,
      depthWrite: false,
      transparent: true,
      blending: NormalBlending,
    });
  }

  dispose(): void {
    this.material.dispose();
    this.shadowMaterial.dispose();
    this.shadowAtlas.dispose();
    this.blit.dispose();
    this.lowResolution.dispose();
    this.quad.dispose();
  }
}
