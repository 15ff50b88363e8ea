/**
 * sdf-2d's soft-shadow trace on the memoised field. Defines: SHADOW_TRACE_COUNT (steps), and
 * OCCLUDER_NEAREST_LIGHT (rays cross occluders; the one nearest the light decides).
 */
export const shadowChunk = /* glsl */ `
uniform vec2 u_fieldUsed; // field texels in use
uniform vec2 u_worldToFieldTexel;
uniform float u_nearestSlack; // half a field texel diagonal, world units
uniform float u_crossStep; // smallest step through an occluder, world units
uniform float u_fieldClamp; // the stored field is clamped to ±this, world units

// The march reads the nearest field texel: one read instead of four filtered ones. A point is up
// to half a texel diagonal (u_nearestSlack) from that texel's centre, so the first read, taken
// just outside a surface, may say "inside": the ray then creeps on by the slack.
float marchField(vec2 texel) {
  ivec2 t = ivec2(clamp(texel, vec2(0.0), u_fieldUsed - 1.0));
  return sdfDecodeField(texelFetch(u_distanceField, t, 0).r);
}

// sdf-2d's heuristic: a ray from p stopped by an occluder r away lets (r / L)^0.3 through, so a
// shadow fades with distance from its occluder. Stopping at the first occluder (the default) lets
// an object standing in another's shadow cast a second, darker shadow inside it. With
// OCCLUDER_NEAREST_LIGHT the ray crosses occluders and the one nearest the light decides.
float shadowTransparency(vec2 p, vec2 lightCenter) {
  vec2 toLight = lightCenter - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 direction = toLight / lightDistance;
  vec2 start = p * u_worldToFieldTexel + 0.5 * u_fieldUsed;
  vec2 step = direction * u_worldToFieldTexel;
  float rayLength = 0.0;
#ifndef OCCLUDER_NEAREST_LIGHT
  for (int j = 0; j < SHADOW_TRACE_COUNT; j++) {
    float d = marchField(start + step * rayLength);
    // Early outs: stuck inside (the ray stops growing) or reached the light (saturates at 1).
    if (d <= 0.0 && j > 0) break;
    rayLength += max(d, u_nearestSlack);
    if (rayLength >= lightDistance) return 1.0;
  }
  return min(1.0, pow(rayLength / lightDistance, 0.3));
#else
  float lastHit = -1.0; // where the ray last entered an occluder
  bool inside = false;
  // Unoccluded rays get SHADOW_TRACE_COUNT steps (their penumbra depends on it); once a ray is
  // occluded it gets as many again to look for occluders nearer the light.
  for (int j = 0; j < 2 * SHADOW_TRACE_COUNT; j++) {
    if (j >= SHADOW_TRACE_COUNT && lastHit < 0.0) break;
    float d = marchField(start + step * rayLength);
    bool hit = d <= 0.0 && j > 0;
    if (hit && !inside) lastHit = rayLength;
    inside = hit;
    // Inside, -d is the way out (at least u_crossStep, so the exit is not approached forever).
    rayLength += hit ? max(-d, u_crossStep) : max(d, u_nearestSlack);
    if (rayLength >= lightDistance) break;
  }
  // Unoccluded: lit if the light was reached, else a penumbra from how far the ray got.
  float r = lastHit >= 0.0 ? lastHit : min(rayLength, lightDistance);
  return min(1.0, pow(r / lightDistance, 0.3));
#endif
}

// Area lights: one ray toward the light's nearest point; the ray's clearance d at distance t,
// against the light's half width seen from p (spread · t), gives a penumbra centred on the ray:
// 0.5 + 0.5 · d / (spread · t). The ray stops where it enters an occluder. The stored field is
// clamped, so the penumbra is at most 0.9 of the clamp wide (else open rays would look occluded).
float areaShadowTransparency(vec2 p, vec2 target, float spread) {
  vec2 toLight = target - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 direction = toLight / lightDistance;
  vec2 start = p * u_worldToFieldTexel + 0.5 * u_fieldUsed;
  vec2 step = direction * u_worldToFieldTexel;
  float rayLength = 0.0;
  float clearance = 1.0;
  for (int j = 0; j < SHADOW_TRACE_COUNT; j++) {
    float d = marchField(start + step * rayLength);
    if (j > 0) clearance = min(clearance, 0.5 + 0.5 * d / clamp(spread * rayLength, u_nearestSlack, 0.9 * u_fieldClamp));
    if (d <= 0.0 && j > 0) break;
    rayLength += max(d, u_nearestSlack);
    if (rayLength >= lightDistance) break;
  }
  return smoothstep(0.0, 1.0, clamp(clearance, 0.0, 1.0));
}
`;
