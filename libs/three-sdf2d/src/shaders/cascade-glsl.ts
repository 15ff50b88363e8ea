import { emissionCodecGlsl } from './emission-glsl.js';
import { storageChunk } from './shading-glsl.js';

/** Reads of the memoised field, shared by the cascade and gather shaders (p: view-space world). */
export const fieldChunk = /* glsl */ `
uniform sampler2D u_distanceField;
uniform vec2 u_fieldUvScale;
uniform vec2 u_fieldUvClamp;
uniform float u_fieldUnscale;
uniform float u_inverted;
uniform vec2 u_viewSize;
uniform ivec2 u_probes0; // cascade-0 probes per axis (the size of every cascade texture)
uniform float u_spacing0; // world distance between cascade-0 probes
${storageChunk(false)}
vec2 fieldUv(vec2 p) { return min(max(p / u_viewSize + 0.5, 0.0) * u_fieldUvScale, u_fieldUvClamp); }
float field(vec2 p) { return sdfDecodeField(texture(u_distanceField, fieldUv(p)).r); }
vec2 gridOrigin() { return -0.5 * u_viewSize; }
`;

/**
 * One cascade: every texel is one probe × one group of four directions (direction-first layout,
 * see gi/layout.ts). It marches the four rays through the memoised field over the cascade's
 * interval; a ray that hits a surface takes the surface's radiance (its emission, plus its colour
 * times last frame's GI light × bounce and the direct lights' light × injection), a ray that
 * gets through takes the cascade above's pre-averaged radiance for the same direction, weighted
 * by its transparency. The mean of the four is stored.
 *
 * Merge clamping: a ray continues into the upper probes' rays, which start beside its end (offset
 * by the probe distance); an upper probe is only used when a short trace from the ray's end
 * reaches its ray's start, so light never steps sideways through a thin wall. With GI_BILINEAR_FIX each ray is instead re-cast to every upper probe's
 * interval start (4× rays, no ringing, and occlusion is exact).
 */
export const cascadeFragmentShader = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
${fieldChunk}
uniform sampler2D u_colorField;
uniform sampler2D u_emissionField; // RGBM, see emissionCodecGlsl
${emissionCodecGlsl}
uniform sampler2D u_previous; // last frame's gathered GI light, one texel per cascade-0 probe
uniform sampler2D u_light; // the direct lights' shadowed sum
uniform vec2 u_lightUvScale;
uniform vec2 u_lightUvClamp;
uniform sampler2D u_upper; // the cascade above (merged already)
uniform bool u_hasUpper;
uniform int u_cascade;
uniform float u_interval0;
uniform float u_minStep;
uniform float u_hitEpsilon;
uniform float u_bounce;
uniform float u_inject;
out vec4 outRadiance;

#define GI_MERGE_STEPS 4

const float TAU = 6.283185307;

/**
 * Radiance of the surface a ray along dir hits at x; only its emission when the ray starts inside
 * the solid (lit false): which face it came through is unknown there, and a start near a thin
 * wall's far face would read that face's light (bounce) into the room behind it.
 */
vec3 surfaceRadiance(vec2 x, vec2 dir, float d, bool lit) {
  vec2 uv = fieldUv(x);
  vec3 emitted = sdfDecodeEmission(texture(u_emissionField, uv));
  if (!lit) return emitted;
  vec3 albedo = texture(u_colorField, uv).rgb;
  // Last frame's light 1.5 probe spacings out along the surface's normal (the field's gradient,
  // or back along the ray where it has none): the side the ray came from. The bilinear read
  // spans one spacing either way, so all four probes it mixes lie outside the solid; read one
  // spacing back along the ray instead, an oblique ray or a wall thinner than two spacings mixed
  // in a probe inside the wall, which holds the light of the wall's other face (bounce through
  // 8–16 px walls at 6-px probes: 16 levels inside a closed box).
  vec2 lightUv = min(max(x / u_viewSize + 0.5, 0.0) * u_lightUvScale, u_lightUvClamp);
  // Uniform branches: a frame without bounce or injected lights skips those reads.
  vec3 incoming = vec3(0.0);
  if (u_bounce > 0.0) {
    vec2 e = vec2(0.25 * u_spacing0, 0.0);
    vec2 g = vec2(field(x + e.xy), field(x + e.yx)) - d;
    vec2 normal = dot(g, g) > 1e-12 ? normalize(g) : -dir;
    vec2 probeUv = (x + normal * (1.5 * u_spacing0) - gridOrigin()) / (u_spacing0 * vec2(u_probes0));
    incoming += u_bounce * texture(u_previous, probeUv).rgb;
  }
  if (u_inject > 0.0) incoming += u_inject * texture(u_light, lightUv).rgb;
  return emitted + albedo * incoming;
}

/** Sphere trace from 'from' along 'dir' for 'len': (radiance, transparency). */
vec4 march(vec2 from, vec2 dir, float len) {
  float t = 0.0;
  vec2 bound = 0.5 * u_viewSize + 4.0 * u_minStep;
  for (int s = 0; s < GI_STEPS; s++) {
    vec2 x = from + dir * t;
    // Nothing lies outside the view: a ray leaving it sees darkness.
    if (any(greaterThan(abs(x), bound))) return vec4(0.0, 0.0, 0.0, 1.0);
    float d = field(x);
    if (d < u_hitEpsilon) return vec4(surfaceRadiance(x, dir, d, s > 0 || d >= 0.0), 0.0);
    t += max(d, u_minStep);
    if (t >= len) return vec4(0.0, 0.0, 0.0, 1.0);
  }
  return vec4(0.0, 0.0, 0.0, 1.0);
}

/**
 * True when the path from a (field value da there) to b crosses no wall (merge clamping). The
 * clear discs around both ends covering the segment settles most cases with one fetch; otherwise
 * a short trace. An end b inside a solid (an upper ray starting in an emitter or a wall, which then
 * sees that solid's surface at once) is reached when the trace enters a solid and stays inside to
 * b; leaving it again first means a wall was crossed. A segment not settled in a few steps counts
 * as blocked (never a leak).
 */
bool reaches(vec2 a, float da, vec2 b) {
  if (da < 0.0) return false;
  float db = field(b);
  vec2 ab = b - a;
  float len = length(ab);
  if (db >= 0.0 && da + db >= len) return true;
  vec2 dir = ab / len;
  float t = da;
  bool entered = false;
  for (int s = 0; s < GI_MERGE_STEPS; s++) {
    t += u_minStep;
    float d = field(a + dir * t);
    if (d < 0.0) {
      if (db >= 0.0) return false;
      entered = true;
    } else if (entered) {
      return false;
    }
    t += abs(d);
    if ((d < 0.0) == (db < 0.0) && t + abs(db) >= len) return true;
  }
  return false;
}

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  int side = 1 << u_cascade; // direction blocks per axis
  ivec2 block = u_probes0 / side; // probes per axis of this cascade
  ivec2 dirBlock = texel / block;
  ivec2 probe = texel - dirBlock * block;
  int group = dirBlock.x + dirBlock.y * side;
  float spacing = u_spacing0 * float(side);
  vec2 P = gridOrigin() + (vec2(probe) + 0.5) * spacing;
  float rays = float(4 * side * side);
  float t0 = u_interval0 * (float(side * side) - 1.0) / 3.0;
  float t1 = u_interval0 * (float(4 * side * side) - 1.0) / 3.0;

  // The four upper probes around P and their bilinear weights.
  int upperSide = 2 * side;
  ivec2 upperBlock = max(block / 2, ivec2(1));
  vec2 u = (vec2(probe) + 0.5) * 0.5 - 0.5;
  ivec2 base = ivec2(floor(u));
  vec2 f = u - vec2(base);
  ivec2 q[4];
  float w[4];
  q[0] = base; q[1] = base + ivec2(1, 0); q[2] = base + ivec2(0, 1); q[3] = base + ivec2(1, 1);
  w[0] = (1.0 - f.x) * (1.0 - f.y); w[1] = f.x * (1.0 - f.y); w[2] = (1.0 - f.x) * f.y; w[3] = f.x * f.y;
  vec2 Q[4];
  for (int k = 0; k < 4; k++) {
    q[k] = clamp(q[k], ivec2(0), upperBlock - 1);
    Q[k] = gridOrigin() + (vec2(q[k]) + 0.5) * 2.0 * spacing;
  }

  // The clear disc around the probe: rays that stay inside it hit nothing (no march), and a
  // merge segment inside it needs no clamping test (free space needs no trace at all).
  float dP = field(P);
  bool open = dP > t1 + u_hitEpsilon;

  vec3 sum = vec3(0.0);
  for (int r = 0; r < 4; r++) {
    int j = group * 4 + r;
    float angle = (float(j) + 0.5) * TAU / rays;
    vec2 dir = vec2(cos(angle), sin(angle));
    ivec2 upperOrigin = ivec2(j % upperSide, j / upperSide) * upperBlock;
#ifdef GI_BILINEAR_FIX
    vec3 merged = vec3(0.0);
    for (int k = 0; k < 4; k++) {
      if (w[k] <= 0.0) continue;
      vec2 from = P + dir * t0;
      vec2 to = Q[k] + dir * t1;
      vec4 hit = march(from, normalize(to - from), length(to - from));
      vec3 L = hit.rgb;
      if (u_hasUpper && hit.a > 0.0) L += hit.a * texelFetch(u_upper, upperOrigin + q[k], 0).rgb;
      merged += w[k] * L;
    }
    sum += merged;
#else
    vec4 hit = open ? vec4(0.0, 0.0, 0.0, 1.0) : march(P + dir * t0, dir, t1 - t0);
    vec3 L = hit.rgb;
    if (u_hasUpper && hit.a > 0.0) {
      // Merge clamping: an upper probe's ray starts beside this one's end; it only continues
      // this ray when nothing lies between the two (else light would step through a wall).
      // Where the field around the end is wider than the offset, nothing can lie between.
      vec2 end = P + dir * t1;
      float clear = 0.0;
      bool cleared = false;
      vec3 upper = vec3(0.0);
      float total = 0.0;
      for (int k = 0; k < 4; k++) {
        if (w[k] <= 0.0) continue;
        // Both ends (and so the segment) inside the probe's clear disc: nothing lies between.
        if (!open || dP <= length(Q[k] + dir * t1 - P)) {
          if (!cleared) { clear = field(end); cleared = true; }
          if (clear < length(Q[k] - P) && !reaches(end, clear, Q[k] + dir * t1)) continue;
        }
        upper += w[k] * texelFetch(u_upper, upperOrigin + q[k], 0).rgb;
        total += w[k];
      }
      if (total > 1e-4) L += hit.a * upper / total;
    }
    sum += L;
#endif
  }
  outRadiance = vec4(0.25 * sum, 1.0);
}
`;

/**
 * Final gather, one texel per cascade-0 probe: cascade 0 holds each probe's mean radiance over
 * all directions, the GI light there, with weight 1 in alpha. A probe inside an object has no
 * light of its own (its rays start in the solid): it is written with weight 0, and the fill pass
 * (shaders/fill-glsl.ts, materials/fill-material.ts) gives it the light of the probes around the object.
 */
export const gatherFragmentShader = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
${fieldChunk}
uniform sampler2D u_cascade0;
out vec4 outLight;

void main() {
  vec2 P = gridOrigin() + (floor(gl_FragCoord.xy) + 0.5) * u_spacing0;
  outLight = field(P) < 0.0 ? vec4(0.0) : vec4(texelFetch(u_cascade0, ivec2(gl_FragCoord.xy), 0).rgb, 1.0);
}
`;
