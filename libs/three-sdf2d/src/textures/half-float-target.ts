import { HalfFloatType, LinearFilter, type NearestFilter, WebGLRenderTarget } from 'three';

/**
 * A 1×1 half-float colour target without depth, named for the inspector; its owner sizes it.
 * The HDR intermediate of the passes that accumulate light (motion-blur history, GI cascades).
 */
export function halfFloatTarget(
  name: string,
  filter: typeof LinearFilter | typeof NearestFilter = LinearFilter,
): WebGLRenderTarget {
  const t = new WebGLRenderTarget(1, 1, {
    depthBuffer: false,
    type: HalfFloatType,
    minFilter: filter,
    magFilter: filter,
  });
  t.texture.name = name;
  return t;
}
