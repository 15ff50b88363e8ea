import { type Texture, Vector2 } from 'three';
import type { FieldTextures } from '../frame.js';

/**
 * Uniforms every material that reads the memoised distance field shares (the light, shading and
 * GI programs decode it the same way), so the decode lives in one place.
 */
export function fieldReadUniforms() {
  return {
    u_distanceField: { value: null as Texture | null },
    u_fieldUvScale: { value: new Vector2(1, 1) },
    u_fieldUvClamp: { value: new Vector2(1, 1) },
    u_fieldUnscale: { value: 1 },
    u_inverted: { value: 1 },
  };
}

/** The uniforms {@link fieldReadUniforms} creates. */
export type FieldReadUniforms = ReturnType<typeof fieldReadUniforms>;

/** Points {@link fieldReadUniforms} at this frame's field. */
export function setFieldReadUniforms(u: FieldReadUniforms, f: FieldTextures): void {
  u.u_distanceField.value = f.distance;
  u.u_fieldUvScale.value.set(f.used.x / f.size.x, f.used.y / f.size.y);
  u.u_fieldUvClamp.value.set((f.used.x - 0.5) / f.size.x, (f.used.y - 0.5) / f.size.y);
  u.u_fieldUnscale.value = f.decodeScale;
  u.u_inverted.value = f.inverted ? -1 : 1;
}
