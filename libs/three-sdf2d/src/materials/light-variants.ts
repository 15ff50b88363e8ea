import type { WebGLRenderer, WebGLRenderTarget } from 'three';
import type { LightDescriptor } from '../lights/descriptor.js';
import { compileMaterials } from './compile.js';
import { LightMaterial } from './light-material.js';

/** Variants kept at most (type mixes seen); later mixes use the program for every type. */
const MAX_VARIANTS = 8;

interface Variant {
  readonly material: LightMaterial;
  ready: boolean;
  readonly compiled: Promise<unknown>;
}

/**
 * Light programs by the mix of light types in the frame. The program for every type is compiled
 * up front and always works; a frame whose lights use fewer types (most scenes: circle lights
 * only) gets a program with only those branches, compiled in the background the first time that
 * mix appears and used once ready, so a new mix never stalls a frame. On SwiftShader a program for
 * one type runs the light loop about twice as fast as the six-type chain.
 */
export class LightVariants {
  readonly all: LightMaterial;
  private readonly variants = new Map<string, Variant>();

  constructor(
    private readonly types: readonly LightDescriptor[],
    private readonly byteField: boolean,
  ) {
    this.all = new LightMaterial({ types, byteField });
  }

  /**
   * The program for a frame whose lights use the types `present` (indices, ascending): its own
   * variant once compiled, else the one for every type. Compiling needs `renderer` and `target`.
   */
  select(renderer: WebGLRenderer, target: WebGLRenderTarget, present: readonly number[]): LightMaterial {
    if (present.length === 0 || present.length >= this.types.length) return this.all;
    const key = present.join(',');
    let v = this.variants.get(key);
    if (!v) {
      if (this.variants.size >= MAX_VARIANTS) return this.all;
      const material = new LightMaterial({ types: this.types, byteField: this.byteField, present });
      // The defines that recompile (steps, occluder rules) as the program for every type has them now.
      material.defines = { ...this.all.defines };
      const variant: Variant = {
        material,
        ready: false,
        // A failed compile (e.g. a lost context) leaves the variant unused: every type's program draws.
        compiled: compileMaterials(renderer, [material], target).then(
          () => {
            variant.ready = true;
          },
          () => undefined,
        ),
      };
      this.variants.set(key, variant);
      v = variant;
    }
    return v.ready ? v.material : this.all;
  }

  /** Resolves once every variant started so far has compiled. */
  settled(): Promise<unknown> {
    return Promise.all([...this.variants.values()].map((v) => v.compiled));
  }

  /** Number of type branches in `material`'s program (for stats and tests). */
  typesIn(material: LightMaterial): number {
    if (material === this.all) return this.types.length;
    for (const [key, v] of this.variants) if (v.material === material) return key.split(',').length;
    return this.types.length;
  }

  dispose(): void {
    this.all.dispose();
    for (const v of this.variants.values()) v.material.dispose();
    this.variants.clear();
  }
}
