import {
  HalfFloatType,
  LinearFilter,
  RedFormat,
  UnsignedByteType,
  Vector2,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import type { FieldEncoding } from '../settings.js';
import { growTo } from './grow.js';

/** The `fieldEncoding` option resolved for `renderer`: 'auto' takes float where it can render to it. */
export function resolveFieldEncoding(
  requested: FieldEncoding | 'auto' | undefined,
  renderer: WebGLRenderer,
): FieldEncoding {
  const encoding = requested ?? 'auto';
  if (encoding !== 'auto' && encoding !== 'float' && encoding !== 'byte')
    throw new Error(`three-sdf2d: fieldEncoding must be 'auto', 'float' or 'byte', not ${String(encoding)}`);
  const floatTargets = renderer.extensions.has('EXT_color_buffer_float');
  if (encoding === 'float' && !floatTargets)
    throw new Error("three-sdf2d: fieldEncoding 'float' needs EXT_color_buffer_float; use 'auto' or 'byte'");
  return encoding === 'auto' ? (floatTargets ? 'float' : 'byte') : encoding;
}

/**
 * The memoised field the distance pass writes and the light pass reads: colour (RGBA8), distance
 * (R16F, or companded R8 without float targets) and the nearest shape's relief (RGBA16F or RGBA8:
 * sag below its top, has-relief weight), linearly filtered. It only grows; a resolution scale
 * changes the part in use, so scales are cheap to change every frame.
 */
export class FieldTarget {
  readonly target: WebGLRenderTarget;
  /** Texels in use (the viewport); the rest of the target is stale. */
  readonly used = new Vector2(1, 1);

  constructor(
    /** Distance stored as companded 8-bit (no float render targets). */
    readonly byteField: boolean,
    /** A fourth attachment holds the nearest object's emission (GI mode; RGBM in RGBA8). */
    readonly withEmission = false,
  ) {
    this.target = new WebGLRenderTarget(1, 1, {
      count: withEmission ? 4 : 3,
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
    const relief = this.target.textures[2]!;
    relief.type = byteField ? UnsignedByteType : HalfFloatType;
    relief.name = 'three-sdf2d.relief';
    // Emission stays RGBA8 (RGBM-encoded radiance, see emissionCodecGlsl): cheaper to write.
    const emission = this.target.textures[3];
    if (emission) emission.name = 'three-sdf2d.emission';
  }

  get color() {
    return this.target.textures[0]!;
  }

  get distance() {
    return this.target.textures[1]!;
  }

  /** The emission attachment, or null when the field was built without it. */
  get emission() {
    return this.target.textures[3] ?? null;
  }

  get relief() {
    return this.target.textures[2]!;
  }

  /** Grows the target if needed and uses `width × height` of it. */
  resize(width: number, height: number): void {
    growTo(this.target, this.used, width, height);
  }

  dispose(): void {
    this.target.dispose();
  }
}
