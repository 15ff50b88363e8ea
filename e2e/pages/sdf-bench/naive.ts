// Variant (a): one full-screen shader evaluating every object at every pixel and shadow step.
import * as THREE from 'three';
import { FullScreenQuad } from 'three/examples/jsm/postprocessing/Pass.js';
import { type BenchScene, backgroundColor, objectColor, SDF2D_INTENSITY_TO_WORLD } from './scene.js';

export function createNaive(renderer: THREE.WebGLRenderer, scene: BenchScene) {
  const n = scene.circles.length;
  // GLSL arrays cannot be empty: a scene without lights gets one black light.
  const l = Math.max(1, scene.lights.length);
  const circles = new Float32Array(n * 4);
  for (const [i, [x, y, r]] of scene.circles.entries()) {
    circles.set([x - scene.width / 2, y - scene.height / 2, r, 0], i * 4);
  }
  const lights = new Float32Array(l * 8);
  lights[2] = 1; // the black stand-in light needs a non-zero falloff distance
  for (const [i, [x, y, r, g, b, k]] of scene.lights.entries()) {
    const world = [x - scene.width / 2, y - scene.height / 2, k * SDF2D_INTENSITY_TO_WORLD, 0];
    lights.set([...world, r, g, b, 0], i * 8);
  }
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3,
    uniforms: {
      u_circles: { value: circles },
      u_lights: { value: lights },
      u_viewSize: { value: new THREE.Vector2(scene.width, scene.height) },
      u_color: { value: new THREE.Vector3(...objectColor(scene.coverage)) },
      u_background: { value: new THREE.Vector3(...backgroundColor(scene.coverage)) },
      u_ambient: { value: scene.coverage ? new THREE.Vector3(1, 1, 1) : new THREE.Vector3(0.25, 0.15, 0.25) },
      u_penetration: { value: scene.coverage ? 1 : 0.75 },
    },
    vertexShader: `precision highp float;
in vec3 position; out vec2 vUv;
void main() { vUv = position.xy * 0.5 + 0.5; gl_Position = vec4(position.xy, 0.0, 1.0); }`,
    fragmentShader: `precision highp float;
#define N ${n}
#define L ${l}
in vec2 vUv; out vec4 outColor;
uniform vec4 u_circles[N]; uniform vec4 u_lights[L * 2];
uniform vec2 u_viewSize; uniform vec3 u_color; uniform vec3 u_background;
uniform vec3 u_ambient; uniform float u_penetration;
float field(vec2 p) {
  float d = 1e9;
  for (int i = 0; i < N; i++) d = min(d, length(p - u_circles[i].xy) - u_circles[i].z);
  return d;
}
void main() {
  vec2 p = (vUv - 0.5) * u_viewSize;
  float d = field(p);
  vec3 lit = vec3(0.0), unshadowed = vec3(0.0);
  for (int i = 0; i < L; i++) {
    vec2 c = u_lights[2 * i].xy;
    float k = u_lights[2 * i].z;
    vec3 color = u_lights[2 * i + 1].rgb;
    float dist = distance(p, c);
    float f = dist / k + 1.0;
    vec3 radiance = color / (f * f);
    unshadowed += radiance;
    vec2 dir = (c - p) / max(dist, 1e-4);
    float ray = 0.0;
    for (int j = 0; j < ${scene.shadowTraceCount}; j++) ray += max(0.0, field(p + dir * ray));
    lit += radiance * min(1.0, pow(ray / max(dist, 1e-4), 0.3));
  }
  vec3 outside = u_background * (u_ambient + lit);
  vec3 inside = u_color * (u_ambient + unshadowed) * u_penetration;
  outColor = vec4(mix(outside, inside, clamp(0.5 - d, 0.0, 1.0)), 1.0);
}`,
  });
  const quad = new FullScreenQuad(material);
  const gl = renderer.getContext();
  const pixel = new Uint8Array(4);
  const strips = Math.max(1, Math.ceil(scene.height / 64));
  return {
    /** Draws in 64-row strips, syncing after each, so no single draw trips the GPU watchdog. */
    render() {
      renderer.setRenderTarget(null);
      renderer.setScissorTest(true);
      for (let s = 0; s < strips; s++) {
        renderer.setScissor(0, s * 64, scene.width, 64);
        quad.render(renderer);
        gl.readPixels(0, s * 64, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      }
      renderer.setScissorTest(false);
    },
    dispose() {
      material.dispose();
      quad.dispose();
    },
  };
}
