import {
  GLSL3,
  HalfFloatType,
  type IUniform,
  LinearFilter,
  Mesh,
  RawShaderMaterial,
  RedFormat,
  Scene,
  type Texture,
  UnsignedByteType,
  Vector2,
  Vector4,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import {
  BYTE_FIELD_KNEE,
  countUniform,
  dataUniform,
  distanceFragmentShader,
  tileVertexShader,
} from '../shaders/distance-glsl.js';
import type { Counts } from '../tiles/variants.js';
import { growTo } from './grow.js';
import { QuadDrawer } from './quad.js';

/** A compiled (or compiling) distance shader for fixed maximum counts per type. */
export interface Variant {
  readonly key: string;
  readonly counts: number[];
  readonly material: RawShaderMaterial;
  ready: boolean;
}

/**
 * Pass 1: draws the memoised field tile by tile into a two-attachment target
 * (colour RGBA8, distance R16F), both linearly filtered.
 * The target only grows; a resolution scale just changes the viewport used, so scales are cheap
 * to change every frame.
 */
export class DistancePass {
  readonly target: WebGLRenderTarget;
  readonly types: ShapeDescriptor[] = [];
  readonly variants = new Map<string, Variant>();
  /** Uniforms shared by reference by every variant (set once per frame). */
  readonly shared = {
    u_clamp: { value: 1 },
    u_fieldScale: { value: 1 },
    u_viewCenter: { value: new Vector2() },
    u_viewSize: { value: new Vector2(1, 1) },
    u_palette: { value: null as Texture | null },
    u_paletteSize: { value: 256 },
  };
  readonly textureUniforms = new Map<string, IUniform<Texture | null>>();
  readonly used = new Vector2(1, 1);
  private readonly quad: QuadDrawer;
  private readonly rect = { value: new Vector4() };
  private readonly solid = { value: 0 };
  private readonly solidColor = { value: new Vector4(1, 1, 1, 1) };
  private pending: Variant[] = [];
  private compiling: Promise<void> | null = null;

  constructor(
    private readonly maxUniformVectors: number,
    /** Store the distance as companded 8-bit (no float render targets). */
    private readonly byteField = false,
  ) {
    this.target = new WebGLRenderTarget(1, 1, {
      count: 2,
      depthBuffer: true,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      type: UnsignedByteType,
    });
    const distance = this.target.textures[1]!;
    distance.type = byteField ? UnsignedByteType : HalfFloatType;
    distance.format = RedFormat;
    distance.name = 'three-sdf2d.distance';
    this.target.textures[0]!.name = 'three-sdf2d.color';
    this.quad = new QuadDrawer(new RawShaderMaterial());
  }

  /** Factor that turns a stored field value back into world units (see the encodings). */
  get decodeScale(): number {
    return this.byteField ? BYTE_FIELD_KNEE * this.shared.u_clamp.value : 1 / this.shared.u_fieldScale.value;
  }

  /** Uniform vectors a variant may use (the rest is kept for the fixed uniforms). */
  get uniformBudget(): number {
    return Math.max(16, this.maxUniformVectors - 24);
  }

  /** Steps of a type that fit the uniform budget alone. */
  stepsOf(type: ShapeDescriptor): number[] {
    return type.steps.filter((s) => s * type.slots <= this.uniformBudget);
  }

  /** Adds a shape type; returns its index. */
  register(type: ShapeDescriptor): number {
    const known = this.types.indexOf(type);
    if (known >= 0) return known;
    if (this.types.some((t) => t.name === type.name))
      throw new Error(`three-sdf2d: two shape types named "${type.name}"`);
    for (const t of type.textures)
      if (!this.textureUniforms.has(t)) this.textureUniforms.set(t, { value: null });
    this.types.push(type);
    return this.types.length - 1;
  }

  /** Grows the target if needed and sets the used viewport. */
  resize(width: number, height: number): void {
    growTo(this.target, this.used, width, height);
  }

  /** The variant for `counts` (aligned with `types`), created and queued for compilation if new. */
  variant(counts: Counts): Variant {
    const key = counts
      .map((c, i) => (c > 0 ? `${this.types[i]!.name}:${c}` : ''))
      .filter(Boolean)
      .join(',');
    let v = this.variants.get(key);
    if (!v) {
      v = { key, counts: [...counts], material: this.createMaterial(counts), ready: false };
      this.variants.set(key, v);
      this.pending.push(v);
    }
    return v;
  }

  /** True when variants wait for {@link compilePending}. */
  get hasQueued(): boolean {
    return this.pending.length > 0;
  }

  /** Number of variants still compiling. */
  get pendingCount(): number {
    let n = 0;
    for (const v of this.variants.values()) if (!v.ready) n++;
    return n;
  }

  /** Compiles every queued variant in parallel (KHR_parallel_shader_compile via compileAsync). */
  compilePending(renderer: WebGLRenderer): Promise<void> {
    if (this.pending.length === 0) return this.compiling ?? Promise.resolve();
    const batch = this.pending;
    this.pending = [];
    const scene = new Scene();
    for (const v of batch) {
      const mesh = new Mesh(this.quad.geometry, v.material);
      mesh.frustumCulled = false;
      scene.add(mesh);
    }
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(this.target);
    const promise = renderer.compileAsync(scene, this.quad.camera);
    renderer.setRenderTarget(previous);
    const done = promise.then(() => {
      for (const v of batch) v.ready = true;
    });
    const all = Promise.all([this.compiling, done]).then(() => undefined);
    this.compiling = all;
    return all;
  }

  /** Clears depth so the chunk draws of this frame start fresh. Call with the target bound. */
  begin(renderer: WebGLRenderer): void {
    renderer.setRenderTarget(this.target);
    renderer.clear(false, true, false);
    this.quad.draws = 0;
  }

  get draws(): number {
    return this.quad.draws;
  }

  /**
   * Draws one tile (NDC rectangle) with `variant`, uploading `lists[t]` objects of each type from
   * the packed per-type data.
   */
  drawTile(
    renderer: WebGLRenderer,
    variant: Variant,
    ndc: Vector4,
    lists: ReadonlyArray<readonly number[]>,
    packed: ReadonlyArray<Float32Array>,
    solid: boolean,
  ): void {
    const uniforms = variant.material.uniforms;
    this.rect.value.copy(ndc);
    this.solid.value = solid ? 1 : 0;
    for (let t = 0; t < this.types.length; t++) {
      const max = variant.counts[t] ?? 0;
      if (max === 0) continue;
      const type = this.types[t]!;
      const list = lists[t] ?? [];
      const target = uniforms[dataUniform(type)]!.value as Float32Array;
      const source = packed[t]!;
      const stride = type.slots * 4;
      for (let k = 0; k < list.length; k++) {
        const from = list[k]! * stride;
        const to = k * stride;
        for (let f = 0; f < stride; f++) target[to + f] = source[from + f]!;
      }
      uniforms[countUniform(type)]!.value = list.length;
    }
    this.quad.draw(renderer, variant.material);
  }

  /** Colour every tile starts from (solid walls, far field). */
  setSolidColor(packedColor: ArrayLike<number>): void {
    this.solidColor.value.set(packedColor[0]!, packedColor[1]!, packedColor[2]!, packedColor[3]!);
  }

  private createMaterial(counts: Counts): RawShaderMaterial {
    const parts = counts.map((count, i) => ({ type: this.types[i]!, count })).filter((p) => p.count > 0);
    const uniforms: Record<string, IUniform> = {
      ...this.shared,
      u_rect: this.rect,
      u_solid: this.solid,
      u_solidColor: this.solidColor,
    };
    for (const p of parts) {
      uniforms[dataUniform(p.type)] = { value: new Float32Array(p.count * p.type.slots * 4) };
      uniforms[countUniform(p.type)] = { value: 0 };
      for (const t of p.type.textures) uniforms[t] = this.textureUniforms.get(t)!;
    }
    const material = new RawShaderMaterial({
      name: `three-sdf2d.distance[${parts.map((p) => `${p.type.name}:${p.count}`).join(',')}]`,
      glslVersion: GLSL3,
      vertexShader: tileVertexShader,
      fragmentShader: distanceFragmentShader(parts, this.byteField),
      uniforms,
      depthTest: true,
      depthWrite: true,
    });
    return material;
  }

  /** Frees the target, every variant program and the quad. */
  dispose(): void {
    this.target.dispose();
    for (const v of this.variants.values()) v.material.dispose();
    this.variants.clear();
    this.pending = [];
    (this.quad.mesh.material as RawShaderMaterial).dispose();
    this.quad.dispose();
  }
}
