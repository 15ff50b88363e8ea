// Renders GPU noise textures and reports their texel statistics; the canvas shows one of them.
import * as THREE from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import {
  createNoiseTexture,
  defineShape,
  type NoiseTexture,
  NoisyPolygon,
  SdfRenderer,
  Shape,
} from 'three-sdf2d';

const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(256, 256);
renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
document.body.appendChild(renderer.domElement);

/** Red channel of every texel, 0–1, row-major. */
function texels(noise: NoiseTexture): Float32Array {
  const { width, height } = noise.renderTarget;
  const bytes = new Uint8Array(width * height * 4);
  renderer.readRenderTargetPixels(noise.renderTarget, 0, 0, width, height, bytes);
  const out = new Float32Array(width * height);
  for (let i = 0; i < out.length; i++) out[i] = (bytes[i * 4] ?? 0) / 255;
  return out;
}

function stats(values: Float32Array, size: number) {
  let sum = 0;
  let min = 1;
  let max = 0;
  for (const v of values) {
    sum += v;
    min = Math.min(min, v);
    max = Math.max(max, v);
  }
  const mean = sum / values.length;
  let variance = 0;
  for (const v of values) variance += (v - mean) ** 2;
  // Seamless tiling: the step across the wrap (last column → first) looks like an ordinary step.
  let inner = 0;
  let wrap = 0;
  for (let y = 0; y < size; y++) {
    const row = y * size;
    for (let x = 0; x < size - 1; x++) inner += Math.abs((values[row + x + 1] ?? 0) - (values[row + x] ?? 0));
    wrap += Math.abs((values[row] ?? 0) - (values[row + size - 1] ?? 0));
  }
  return {
    mean,
    std: Math.sqrt(variance / values.length),
    min,
    max,
    meanStep: inner / (size * (size - 1)),
    meanWrapStep: wrap / size,
  };
}

function difference(a: Float32Array, b: Float32Array): number {
  let d = 0;
  for (let i = 0; i < a.length; i++) d += Math.abs((a[i] ?? 0) - (b[i] ?? 0));
  return d / a.length;
}

const noise = createNoiseTexture(renderer, { size: 128, scale: 15, amplitude: 1 });
const base = texels(noise);
const other = createNoiseTexture(renderer, { size: 128, scale: 15, amplitude: 1, seed: 7 });
const flat = createNoiseTexture(renderer, { size: 64, amplitude: 0 });
const fine = createNoiseTexture(renderer, { size: 128, scale: 40, amplitude: 1 });
const half = createNoiseTexture(renderer, { size: 64, scale: 15, amplitude: 1, type: THREE.HalfFloatType });
function halfTexels(n: NoiseTexture): Float32Array {
  const raw = new Uint16Array(64 * 64 * 4);
  renderer.readRenderTargetPixels(n.renderTarget, 0, 0, 64, 64, raw);
  return Float32Array.from({ length: 64 * 64 }, (_, i) => THREE.DataUtils.fromHalfFloat(raw[i * 4] ?? 0));
}

// Show the texture tiled 2×2 so a seam would be visible in the screenshot.
const show = new FullScreenQuad(
  new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { map: { value: noise.texture } },
    vertexShader: 'out vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader:
      'uniform sampler2D map; in vec2 vUv; out vec4 c; void main() { c = vec4(texture(map, vUv * 2.0).rrr, 1.0); }',
  }),
);
const draw = () => {
  renderer.setRenderTarget(null);
  show.render(renderer);
};
draw();

/** A user shape whose radius is read from a user texture: 20 + 40 × red. */
const maskedDisc = defineShape<MaskedDisc>({
  name: 'maskedDisc',
  properties: { center: 'position' },
  textures: ['userMask'],
  glsl: 'float sdf(vec2 p, vec2 c) { return length(p - c) - (20.0 + 40.0 * texture(userMask, vec2(0.5)).r); }',
  lowerBound: (s, p) => p.distanceTo(s.center) - 60,
});
class MaskedDisc extends Shape {
  readonly descriptor = maskedDisc;
  constructor(public center: THREE.Vector2) {
    super({ color: 0xff0000 });
  }
}
function maskTexture(value: number): THREE.DataTexture {
  const t = new THREE.DataTexture(new Uint8Array([value, value, value, 255]), 1, 1);
  t.needsUpdate = true;
  return t;
}

/** Renders `drawables` into a 128² target (world = pixels) and returns the red channel, 0–255. */
async function renderSdf(textures: Record<string, THREE.Texture>, ...shapes: Shape[]): Promise<Uint8Array> {
  const target = new THREE.WebGLRenderTarget(128, 128);
  const sdf = new SdfRenderer(renderer, {
    width: 128,
    height: 128,
    settings: { textures, ambientLight: new THREE.Color(1, 1, 1), tileMultiplier: 2, distanceScale: 1 },
  });
  sdf.setViewArea(new THREE.Vector2(0, 0), new THREE.Vector2(128, 128));
  sdf.add(...shapes);
  await sdf.compile();
  sdf.render(target);
  const rgba = new Uint8Array(128 * 128 * 4);
  renderer.readRenderTargetPixels(target, 0, 0, 128, 128, rgba);
  sdf.dispose();
  target.dispose();
  return rgba.filter((_, i) => i % 4 === 1); // green: 0 inside the red shape, high outside
}
const inside = (green: Uint8Array) => green.reduce((n, g) => n + (g < 128 ? 1 : 0), 0);
const centre = new THREE.Vector2(64, 64);
const smallDisc = await renderSdf({ userMask: maskTexture(0) }, new MaskedDisc(centre));
const bigDisc = await renderSdf({ userMask: maskTexture(255) }, new MaskedDisc(centre));
const square = [
  new THREE.Vector2(24, 24),
  new THREE.Vector2(104, 24),
  new THREE.Vector2(104, 104),
  new THREE.Vector2(24, 104),
];
const polygon = (noise?: THREE.Texture) =>
  renderSdf(
    noise ? { noiseTexture: noise } : {},
    new NoisyPolygon(
      square.map((v) => v.clone()),
      { noiseAmplitude: 10, noiseScale: 64, color: 0xff0000 },
    ),
  );
const withGpuNoise = await polygon(noise.texture);
const withOtherGpuNoise = await polygon(other.texture);
const withBuiltInNoise = await polygon();
const pixelsDiffering = (a: Uint8Array, b: Uint8Array) =>
  a.reduce((n, v, i) => n + (Math.abs(v - (b[i] ?? 0)) > 64 ? 1 : 0), 0);
draw();

Object.assign(window, {
  __shapes: {
    // π·20² ≈ 1257 and π·60² ≈ 11310 pixels
    smallDiscArea: inside(smallDisc),
    bigDiscArea: inside(bigDisc),
    polygonArea: inside(withGpuNoise),
    gpuVersusBuiltIn: pixelsDiffering(withGpuNoise, withBuiltInNoise),
    gpuVersusOtherSeed: pixelsDiffering(withGpuNoise, withOtherGpuNoise),
  },
});

Object.assign(window, {
  __noise: {
    base: stats(base, 128),
    fine: stats(texels(fine), 128),
    flat: stats(texels(flat), 64),
    half: stats(halfTexels(half), 64),
    seedDifference: difference(base, texels(other)),
  },
  /** Loses and restores the context, then reports how far the texels moved from before. */
  __loseAndRestore: async () => {
    const ext = renderer.getContext().getExtension('WEBGL_lose_context');
    if (!ext) throw new Error('no WEBGL_lose_context');
    const canvas = renderer.domElement;
    const restored = new Promise((resolve) =>
      canvas.addEventListener('webglcontextrestored', resolve, { once: true }),
    );
    ext.loseContext();
    await new Promise((r) => setTimeout(r, 50));
    ext.restoreContext();
    await restored;
    await new Promise((r) => setTimeout(r, 0));
    draw();
    return difference(base, texels(noise));
  },
  __ready: true,
});
