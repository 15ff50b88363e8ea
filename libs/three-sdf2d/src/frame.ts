/**
 * The records a frame passes from stage to stage (the bottom floor of the package: it imports
 * nothing of it, so shaders, materials and passes can all name them). Each stage writes its record
 * in place every frame (no allocation); the next stage reads it.
 *
 * field → {@link FieldTextures} → light sums → {@link LightSums} → GI → {@link GiLight} → shading
 */
import type { Texture, Vector2 } from 'three';

/** The memoised field as the light, GI and shading stages read it (written by the field stage). */
export interface FieldTextures {
  readonly color: Texture;
  readonly distance: Texture;
  /** The relief attachment: sag, has-relief weight, occluder height code (see distance-glsl.ts). */
  readonly relief: Texture;
  /** Some visible shape has a relief (relief shading on) / a finite height (height-aware traces). */
  readonly hasRelief: boolean;
  readonly hasHeights: boolean;
  /** Texels in use and the texture's full size (it only grows). */
  readonly used: Vector2;
  readonly size: Vector2;
  /** World units per stored unit (see DistancePass.decodeScale). */
  readonly decodeScale: number;
  /** World size of the view. */
  readonly viewSize: Vector2;
  /** The stored field is clamped to ±this (world units). */
  readonly clampDistance: number;
  readonly inverted: boolean;
  /** The nearest object's emission (GI builds only; RGBM in RGBA8), else null. */
  readonly emission: Texture | null;
}

/** The frame's binned lights as textures (what the shading reads of them besides the sums). */
export interface LightTable {
  readonly data: Texture;
  readonly list: Texture;
  readonly tiles: Texture;
  readonly tiling: { readonly grid: number };
}

/** The two light sums (written by the light-sum stage, read by GI and the shading). */
export interface LightSums {
  /** Σ radiance × shadow transparency. */
  readonly shadowed: Texture;
  /** Σ radiance (for light penetration). */
  readonly unshadowed: Texture;
  readonly used: Vector2;
  readonly size: Vector2;
  /** No light reached the view this frame: both sums are zero. */
  readonly empty: boolean;
  /** The binned lights the sums were made of. */
  readonly table: LightTable;
}

/** The GI light as the shading reads it: one texel per cascade-0 probe over the view. */
export interface GiLight {
  readonly texture: Texture;
  /** vUv (0–1 over the view) × this = uv in the texture. */
  readonly uvScale: Vector2;
  readonly intensity: number;
}

/** A record a stage fills in place (the stage's `output`). */
export type Writable<T> = { -readonly [K in keyof T]: T[K] };
