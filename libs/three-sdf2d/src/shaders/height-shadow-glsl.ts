/**
 * Shadow traces with finite-height occluders, compiled into the light pass under
 * `#define OCCLUDER_HEIGHTS` (only while some visible shape has a finite `height`, so other scenes
 * run shadow-glsl.ts's traces unchanged). Appended after shadowChunk.
 *
 * The pixel is on the ground and the light `lightHeight` above it, so the ray toward the light is
 * `rise × t` high at distance t. Where the ray enters an occluder (the field turns negative) the
 * occluder's height h is read from the relief attachment (the nearest shape's, as the distance pass
 * memoised it: channel b, stored h / (h + clamp)). The ray keeps rising while it crosses the shape,
 * so the entry is its lowest point there: a ray above h passes over the whole shape, a ray below
 * is stopped. A soft band (the top 10 % of h, plus half a texel) keeps the shadow's end from
 * stepping. Approximations: an occluder is a flat-topped prism of its own height; where shapes
 * overlap, the height is the nearest (deepest) one's at the entry texel.
 */
export const heightShadowChunk = /* glsl */ `
#ifdef OCCLUDER_HEIGHTS
uniform sampler2D u_heightField;

// Share of a ray at rayHeight that passes over the occluder under field texel \`texel\` (0: stopped).
float passOver(vec2 texel, float rayHeight) {
  ivec2 t = ivec2(clamp(texel, vec2(0.0), u_fieldUsed - 1.0));
  float e = texelFetch(u_heightField, t, 0).b;
  if (e > 0.9997) return 0.0; // infinitely tall
  float h = u_fieldClamp * e / (1.0 - e);
  return smoothstep(0.9 * h - u_nearestSlack, h, rayHeight);
}

// The march step: out of an occluder inside one; beside one the ray passes over, a crossing step
// instead of creeping along its surface by the slack (grazing rays would run out of steps and
// draw the old, endless shadow's edges as thin lines).
float marchStep(vec2 texel, float d, bool hit, float rayHeight) {
  if (hit) return max(-d, u_crossStep);
  if (d < u_crossStep && passOver(texel, rayHeight) > 0.99) return u_crossStep;
  return max(d, u_nearestSlack);
}

// sdf-2d's heuristic as shadowTransparency, but each occluder the ray enters stops only the share
// of the ray below its top; the rest marches on through it (occluded rays get up to twice the steps).
float heightShadowTransparency(vec2 p, vec2 lightCenter, float lightHeight) {
  vec2 toLight = lightCenter - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 start = p * u_worldToFieldTexel + 0.5 * u_fieldUsed;
  vec2 step = toLight / lightDistance * u_worldToFieldTexel;
  float rise = lightHeight / lightDistance;
  float rayLength = 0.0;
  bool inside = false;
  bool entered = false;
#ifndef OCCLUDER_NEAREST_LIGHT
  float open = 1.0; // share of the ray not stopped yet
  float lit = 0.0; // light let through by the stopped shares
#else
  float lastHit = -1.0; // the last entry that stopped part of the ray, and that part
  float lastStop = 0.0;
#endif
  for (int j = 0; j < 2 * SHADOW_TRACE_COUNT; j++) {
    if (j >= SHADOW_TRACE_COUNT && !entered) break;
    vec2 texel = start + step * rayLength;
    float d = marchField(texel);
    bool hit = d <= 0.0 && j > 0;
    if (hit && !inside) {
      entered = true;
      float f = passOver(texel, rise * rayLength);
#ifndef OCCLUDER_NEAREST_LIGHT
      lit += open * (1.0 - f) * pow(rayLength / lightDistance, 0.3);
      open *= f;
      if (open < 0.01) return min(1.0, lit);
#else
      if (f < 0.999) { lastHit = rayLength; lastStop = 1.0 - f; }
#endif
    }
    inside = hit;
    rayLength += marchStep(texel, d, hit, rise * rayLength);
    if (rayLength >= lightDistance) break;
  }
  float free = min(1.0, pow(min(rayLength, lightDistance) / lightDistance, 0.3));
#ifndef OCCLUDER_NEAREST_LIGHT
  return min(1.0, lit + open * free);
#else
  return lastHit < 0.0 ? free : mix(free, pow(lastHit / lightDistance, 0.3), lastStop);
#endif
}

// areaShadowTransparency with heights: a sample of an occluder the ray passes over does not narrow
// the clearance, and the ray marches on through such occluders.
float heightAreaShadowTransparency(vec2 p, vec2 target, float spread, float lightHeight) {
  vec2 toLight = target - p;
  float lightDistance = length(toLight);
  if (lightDistance < 1e-4) return 1.0;
  vec2 start = p * u_worldToFieldTexel + 0.5 * u_fieldUsed;
  vec2 step = toLight / lightDistance * u_worldToFieldTexel;
  float rise = lightHeight / lightDistance;
  float rayLength = 0.0;
  float clearance = 1.0;
  bool entered = false;
  for (int j = 0; j < 2 * SHADOW_TRACE_COUNT; j++) {
    if (j >= SHADOW_TRACE_COUNT && !entered) break;
    vec2 texel = start + step * rayLength;
    float d = marchField(texel);
    bool hit = d <= 0.0 && j > 0;
    float c = 0.5 + 0.5 * d / clamp(spread * rayLength, u_nearestSlack, 0.9 * u_fieldClamp);
    float rayHeight = rise * rayLength;
    if (j > 0 && c < clearance) {
      float f = passOver(texel, rayHeight);
      clearance = min(clearance, mix(c, 1.0, f));
      if (hit && f < 0.5) break;
      entered = entered || hit;
    }
    rayLength += marchStep(texel, d, hit, rayHeight);
    if (rayLength >= lightDistance) break;
  }
  return smoothstep(0.0, 1.0, clamp(clearance, 0.0, 1.0));
}
#endif
`;
