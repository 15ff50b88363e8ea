// runAnimation on real requestAnimationFrame, and a QualityAutoscaler driving a GPU load whose cost
// is proportional to the pixels of two passes at the distance / lights scales (like the SDF passes).
import * as THREE from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import {
  type AnimationFrame,
  QualityAutoscaler,
  type QualityAutoscalerEventMap,
  runAnimation,
} from 'three-sdf2d';

const width = 320;
const height = 240;
const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);

/** A full-screen pass costing `iterations` loop steps per pixel. */
function heavyMaterial(): THREE.ShaderMaterial {
  return new THREE.ShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: { iterations: { value: 1 }, time: { value: 0 }, source: { value: null } },
    vertexShader: 'out vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
    fragmentShader: `
      uniform int iterations; uniform float time; uniform sampler2D source;
      in vec2 vUv; out vec4 color;
      void main() {
        float v = texture(source, vUv).r;
        vec2 p = vUv;
        for (int i = 0; i < 4096; i++) { if (i >= iterations) break; p = fract(p * 1.37 + vec2(v, time)); v += p.x * 0.001; }
        color = vec4(fract(v), p, 1.0);
      }`,
  });
}
const distanceMaterial = heavyMaterial();
const lightsMaterial = heavyMaterial();
const distanceQuad = new FullScreenQuad(distanceMaterial);
const lightsQuad = new FullScreenQuad(lightsMaterial);
const distanceTarget = new THREE.WebGLRenderTarget(1, 1);
const lightsTarget = new THREE.WebGLRenderTarget(1, 1);
const blit = new FullScreenQuad(new THREE.MeshBasicMaterial({ map: lightsTarget.texture }));

const params = new URLSearchParams(location.search);
const state = { iterations: Number(params.get('iterations') ?? 400) };
const changes: Array<Omit<QualityAutoscalerEventMap['change'], 'scales'> & { at: number }> = [];
const measures: Array<{ fps: number; level: number; at: number }> = [];
const frames: Array<Pick<AnimationFrame, 'time' | 'delta' | 'rawDelta' | 'resumed' | 'wasHidden' | 'frame'>> =
  [];

let scales = { distanceScale: 0.33, lightsScale: 1 };
const autoscaler = new QualityAutoscaler({
  apply: (s) => {
    scales = { ...s };
  },
  targetFps: Number(params.get('target') ?? 30),
  enabled: params.get('autoscale') !== 'off',
});
autoscaler.addEventListener('change', (e) =>
  changes.push({
    level: e.level,
    previousLevel: e.previousLevel,
    fps: e.fps,
    reason: e.reason,
    at: performance.now(),
  }),
);
autoscaler.addEventListener('measure', (e) =>
  measures.push({ fps: e.fps, level: e.level, at: performance.now() }),
);

function draw(time: number): void {
  const dw = Math.max(1, Math.round(width * scales.distanceScale));
  const dh = Math.max(1, Math.round(height * scales.distanceScale));
  if (distanceTarget.width !== dw || distanceTarget.height !== dh) distanceTarget.setSize(dw, dh);
  const lw = Math.max(1, Math.round(width * scales.lightsScale));
  const lh = Math.max(1, Math.round(height * scales.lightsScale));
  if (lightsTarget.width !== lw || lightsTarget.height !== lh) lightsTarget.setSize(lw, lh);
  for (const [m, src] of [
    [distanceMaterial, null],
    [lightsMaterial, distanceTarget.texture],
  ] as const) {
    (m.uniforms.iterations as { value: number }).value = state.iterations;
    (m.uniforms.time as { value: number }).value = time;
    (m.uniforms.source as { value: THREE.Texture | null }).value = src;
  }
  renderer.setRenderTarget(distanceTarget);
  distanceQuad.render(renderer);
  renderer.setRenderTarget(lightsTarget);
  lightsQuad.render(renderer);
  renderer.setRenderTarget(null);
  blit.render(renderer);
  // Wait for the GPU so the frame time is the GPU time, as it would be on a GPU-bound page.
  const gl = renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}

const mode = params.get('mode') ?? 'loop';
const stopAfter = Number(params.get('frames') ?? 0);
const loop = runAnimation(
  (f) => {
    frames.push({
      time: f.time,
      delta: f.delta,
      rawDelta: f.rawDelta,
      resumed: f.resumed,
      wasHidden: f.wasHidden,
      frame: f.frame,
    });
    if (mode === 'autoscale') draw(f.time);
    return stopAfter === 0 || f.frame + 1 < stopAfter;
  },
  { maxDelta: 0.1, ...(mode === 'autoscale' ? { frameListener: autoscaler } : {}) },
);

Object.assign(window, {
  __runtime: {
    frames,
    changes,
    measures,
    autoscaler: () => ({ level: autoscaler.level, scales: autoscaler.scales, enabled: autoscaler.enabled }),
    setIterations: (n: number) => {
      state.iterations = n;
    },
    running: () => loop.running,
    /**
     * Headless Chromium never hides a tab, so this stands in for it: the document reports hidden
     * and the main thread is held for `ms`, so no animation frame runs, as in a background tab.
     */
    hideFor: (ms: number) => {
      let hidden = true;
      Object.defineProperty(document, 'hidden', { configurable: true, get: () => hidden });
      document.dispatchEvent(new Event('visibilitychange'));
      const end = performance.now() + ms;
      while (performance.now() < end) {}
      hidden = false;
      document.dispatchEvent(new Event('visibilitychange'));
    },
  },
  __ready: true,
});
