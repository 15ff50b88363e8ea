import {
  GLSL3,
  LinearFilter,
  NoColorSpace,
  RepeatWrapping,
  ShaderMaterial,
  type Texture,
  type TextureDataType,
  UnsignedByteType,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import { noiseFragmentShader, noiseVertexShader } from '../shaders/noise-glsl.js';

/** Options of {@link createNoiseTexture}; defaults are sdf-2d's `renderNoise` suggestion. */
export interface NoiseTextureOptions {
  /** Texture width and height in texels. @defaultValue 256 */
  size?: number;
  /** Noise cells across the texture (rounded to an integer so it tiles). @defaultValue 15 */
  scale?: number;
  /** Contrast: values are 0.5 ± amplitude / 2, clamped to [0, 1]. @defaultValue 1 */
  amplitude?: number;
  /** Octaves of fractal noise, each at twice the frequency and half the weight. @defaultValue 1 */
  octaves?: number;
  /** Different seeds give unrelated patterns. @defaultValue 0 */
  seed?: number;
  /** Texel type; `HalfFloatType` for smoother displacement where float targets render. @defaultValue UnsignedByteType */
  type?: TextureDataType;
}

/** A GPU-rendered, tileable noise texture that redraws itself after a WebGL context loss. */
export interface NoiseTexture {
  /** Sample `.r` (0–1, mean 0.5); repeat-wrapped and linearly filtered. */
  readonly texture: Texture;
  readonly renderTarget: WebGLRenderTarget;
  /** Renders the noise again, e.g. with new options. */
  update(options?: Omit<NoiseTextureOptions, 'size' | 'type'>): void;
  /** Frees the target and the shader, and stops listening for context restores. */
  dispose(): void;
}

/**
 * Renders gradient noise into a render target on the GPU (the counterpart of sdf-2d's
 * `renderNoise(size, 15, 1)`), for `settings.textures.noiseTexture` of NoisyPolygon and
 * InvertedTunnel or any custom shape that lists a texture name in `textures`.
 *
 * @example
 * ```ts
 * const noise = createNoiseTexture(renderer, { size: 256, scale: 15, amplitude: 1 });
 * sdf.setSettings({ textures: { noiseTexture: noise.texture } });
 * ```
 */
export function createNoiseTexture(renderer: WebGLRenderer, options: NoiseTextureOptions = {}): NoiseTexture {
  const size = options.size ?? 256;
  const target = new WebGLRenderTarget(size, size, {
    type: options.type ?? UnsignedByteType,
    minFilter: LinearFilter,
    magFilter: LinearFilter,
    wrapS: RepeatWrapping,
    wrapT: RepeatWrapping,
    depthBuffer: false,
    colorSpace: NoColorSpace, // data, not colour: no sRGB conversion
  });
  target.texture.name = 'three-sdf2d.noise';
  const material = new ShaderMaterial({
    name: 'three-sdf2d.noise',
    glslVersion: GLSL3,
    vertexShader: noiseVertexShader,
    fragmentShader: noiseFragmentShader,
    uniforms: {
      period: { value: 15 },
      amplitude: { value: 1 },
      seed: { value: 0 },
      octaves: { value: 1 },
    },
    depthTest: false,
    depthWrite: false,
  });
  const quad = new FullScreenQuad(material);
  let current = { scale: 15, amplitude: 1, octaves: 1, seed: 0, ...withoutSize(options) };

  const render = (): void => {
    const u = material.uniforms;
    (u.period as { value: number }).value = Math.max(1, Math.round(current.scale));
    (u.amplitude as { value: number }).value = current.amplitude;
    (u.seed as { value: number }).value = Math.max(0, Math.floor(current.seed)) >>> 0;
    (u.octaves as { value: number }).value = Math.min(8, Math.max(1, Math.floor(current.octaves)));
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(target);
    quad.render(renderer);
    renderer.setRenderTarget(previous);
  };

  // A restored context has lost every target's pixels; three re-creates the GL objects lazily,
  // but only a redraw brings the noise back. Deferred so three's own restore handler runs first.
  const canvas = renderer.domElement;
  const onRestored = (): void => void queueMicrotask(render);
  canvas.addEventListener('webglcontextrestored', onRestored);
  render();

  return {
    texture: target.texture,
    renderTarget: target,
    update(next = {}) {
      current = { ...current, ...next };
      render();
    },
    dispose() {
      canvas.removeEventListener('webglcontextrestored', onRestored);
      quad.dispose();
      material.dispose();
      target.dispose();
    },
  };
}

function withoutSize(o: NoiseTextureOptions): {
  scale?: number;
  amplitude?: number;
  octaves?: number;
  seed?: number;
} {
  const out: { scale?: number; amplitude?: number; octaves?: number; seed?: number } = {};
  if (o.scale !== undefined) out.scale = o.scale;
  if (o.amplitude !== undefined) out.amplitude = o.amplitude;
  if (o.octaves !== undefined) out.octaves = o.octaves;
  if (o.seed !== undefined) out.seed = o.seed;
  return out;
}
