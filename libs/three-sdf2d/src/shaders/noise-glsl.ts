/**
 * Tileable 2D gradient (Perlin-style) noise. The lattice has `period` cells across the texture and
 * hashes lattice corners modulo the period, so the texture repeats seamlessly with RepeatWrapping.
 * Octaves double the period, which keeps them tileable too. Output: 0.5 ± amplitude / 2 in red
 * (and every channel), clamped to [0, 1] so shapes can rely on |2n − 1| ≤ 1.
 */
export const noiseFragmentShader = /* glsl */ `
precision highp float;
precision highp int;

uniform float period;
uniform float amplitude;
uniform uint seed;
uniform int octaves;
in vec2 vUv;
layout(location = 0) out vec4 outColor;

// Integer hash (PCG-style mix): well distributed, stable across GPUs, no sin() precision issues.
uint hash(uvec2 p) {
  uint h = p.x * 747796405u + p.y * 2891336453u + seed * 277803737u;
  h ^= h >> 16u;
  h *= 2654435769u;
  h ^= h >> 13u;
  h *= 1274126177u;
  h ^= h >> 16u;
  return h;
}

vec2 gradient(ivec2 cell, int p) {
  ivec2 wrapped = ((cell % p) + p) % p;
  float angle = float(hash(uvec2(wrapped))) * (6.28318530718 / 4294967296.0);
  return vec2(cos(angle), sin(angle));
}

float perlin(vec2 x, int p) {
  vec2 i = floor(x);
  vec2 f = x - i;
  ivec2 c = ivec2(i);
  float a = dot(gradient(c, p), f);
  float b = dot(gradient(c + ivec2(1, 0), p), f - vec2(1.0, 0.0));
  float d = dot(gradient(c + ivec2(0, 1), p), f - vec2(0.0, 1.0));
  float e = dot(gradient(c + ivec2(1, 1), p), f - vec2(1.0, 1.0));
  vec2 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0); // quintic fade: continuous derivatives
  // 2D Perlin noise lies within ±sqrt(0.5); scale it to about ±1.
  return 1.41421356 * mix(mix(a, b, u.x), mix(d, e, u.x), u.y);
}

void main() {
  float value = 0.0;
  float weight = 1.0;
  float total = 0.0;
  int p = int(period);
  for (int o = 0; o < 8; o++) {
    if (o >= octaves) break;
    value += weight * perlin(vUv * float(p), p);
    total += weight;
    weight *= 0.5;
    p *= 2;
  }
  float n = clamp(0.5 + 0.5 * amplitude * value / total, 0.0, 1.0);
  outColor = vec4(n, n, n, 1.0);
}
`;

export const noiseVertexShader = /* glsl */ `
out vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
`;
