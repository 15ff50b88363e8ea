import type { WebGLRenderer, WebGLRenderTarget } from 'three';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import { compileMaterials } from '../materials/compile.js';
import { DistanceFrameUniforms, DistanceMaterial } from '../materials/distance-material.js';
import { type Counts, singleTypeVariants } from '../tiles/variants.js';

/** A compiled (or compiling) distance program for fixed maximum counts per type. */
export interface Variant {
  readonly key: string;
  readonly counts: readonly number[];
  readonly material: DistanceMaterial;
  ready: boolean;
}

/**
 * The shape types of a renderer and their distance programs: one per combination of per-type
 * maximum counts, created on demand and compiled in parallel batches.
 */
export class DistancePrograms {
  readonly types: ShapeDescriptor[] = [];
  readonly variants = new Map<string, Variant>();
  /** Uniforms every variant shares. */
  readonly frame = new DistanceFrameUniforms();
  private pending: Variant[] = [];
  private compiling: Promise<void> | null = null;

  constructor(
    private readonly maxUniformVectors: number,
    private readonly byteField: boolean,
    /** Programs also write emission (GI mode). */
    private readonly emission = false,
  ) {}

  /** Uniform vectors a variant may use (the rest is kept for the fixed uniforms). */
  get uniformBudget(): number {
    return Math.max(16, this.maxUniformVectors - 24);
  }

  /** Steps of a type that fit the uniform budget alone. */
  stepsOf(type: ShapeDescriptor): number[] {
    return type.steps.filter((s) => s * type.slots <= this.uniformBudget);
  }

  /** Adds a shape type (queuing its single-type variants); returns its index. */
  register(type: ShapeDescriptor): number {
    const known = this.types.indexOf(type);
    if (known >= 0) return known;
    if (this.types.some((t) => t.name === type.name))
      throw new Error(`three-sdf2d: two shape types named "${type.name}"`);
    for (const t of type.textures) this.frame.texture(t);
    this.types.push(type);
    const index = this.types.length - 1;
    const steps = this.types.map((t) => this.stepsOf(t));
    for (const v of singleTypeVariants(steps)) if (v[index]! > 0) this.variant(v);
    this.variant(steps.map(() => 0));
    return index;
  }

  /** The variant for `counts` (aligned with `types`), created and queued for compilation if new. */
  variant(counts: Counts): Variant {
    const key = counts
      .map((c, i) => (c > 0 ? `${this.types[i]!.name}:${c}` : ''))
      .filter(Boolean)
      .join(',');
    let v = this.variants.get(key);
    if (!v) {
      const material = new DistanceMaterial(this.types, counts, this.frame, this.byteField, this.emission);
      v = { key, counts: material.counts, material, ready: false };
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
  compilePending(renderer: WebGLRenderer, target: WebGLRenderTarget): Promise<void> {
    if (this.pending.length === 0) return this.compiling ?? Promise.resolve();
    const batch = this.pending;
    this.pending = [];
    const done = compileMaterials(
      renderer,
      batch.map((v) => v.material),
      target,
    ).then(() => {
      for (const v of batch) v.ready = true;
    });
    const all = Promise.all([this.compiling, done]).then(() => undefined);
    this.compiling = all;
    return all;
  }

  dispose(): void {
    for (const v of this.variants.values()) v.material.dispose();
    this.variants.clear();
    this.pending = [];
  }
}
