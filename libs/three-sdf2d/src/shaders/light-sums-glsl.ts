import type { PropertyLayout } from '../drawables/descriptor.js';
import type { LightDescriptor } from '../lights/descriptor.js';
import { INVISIBLE_LEVEL } from '../lights/reach.js';
import { LIGHT_TEXTURE_WIDTH, lightStride } from '../lights/texture-layout.js';
import { heightShadowChunk } from './height-shadow-glsl.js';
import { renameSnippet } from './pack-glsl.js';
import { storageChunk } from './shading-glsl.js';
import { shadowChunk } from './shadow-glsl.js';

const components = ['x', 'y', 'z', 'w'];

/**
 * Reads of one light's properties from the texels `L1`, `L2`… after its header. The declarations
 * fetch only the texels this type's layout uses (a circle light reads two, whatever the stride).
 */
export function texelArguments(layout: ReadonlyArray<PropertyLayout>): {
  declarations: string;
  args: string[];
} {
  const read = (offset: number, width: number) =>
    `L${1 + Math.floor(offset / 4)}.${components.slice(offset % 4, (offset % 4) + width).join('')}`;
  const used = new Set<number>();
  const lines: string[] = [];
  const args: string[] = [];
  for (const p of layout) {
    const floats = p.isArray ? 2 * p.count : p.kind === 'float' ? 1 : p.kind === 'color' ? 3 : 2;
    for (let f = p.offset; f < p.offset + floats; f++) used.add(1 + Math.floor(f / 4));
    if (p.isArray) {
      const local = `a_${p.name}`;
      lines.push(`vec2 ${local}[${p.count}];`);
      for (let k = 0; k < p.count; k++) lines.push(`${local}[${k}] = ${read(p.offset + 2 * k, 2)};`);
      args.push(local);
    } else args.push(read(p.offset, floats));
  }
  const fetches = [...used].sort((a, b) => a - b).map((t) => `vec4 L${t} = lightTexel(base + ${t});`);
  return { declarations: [...fetches, ...lines].join('\n      '), args };
}

export const centerOf = (type: LightDescriptor, args: string[]) =>
  args[type.layout.findIndex((p) => p.name === 'center')]!;

/**
 * One branch of a dispatch over the light types present (`present`: their type indices). A program
 * made for one type has no branch at all; SwiftShader runs every branch of a chain its SIMD lanes
 * may take, so a chain of six types costs several times one.
 */
export function dispatch(
  types: readonly LightDescriptor[],
  present: readonly number[],
  branch: (type: LightDescriptor) => string,
): string {
  if (present.length === 1) return `{\n      ${branch(types[present[0]!]!)}\n    }`;
  return present.map((i) => `if (type == ${i}) {\n      ${branch(types[i]!)}\n    }`).join(' else ');
}

/** Radiance and centre of one light type (its texels are fetched in the branch). */
function radianceBranch(type: LightDescriptor): string {
  const { declarations, args } = texelArguments(type.layout);
  return `
      ${declarations}
      radiance = light_${type.name}(q, ${args.join(', ')});
      center = ${centerOf(type, args)};`;
}

/** Shadow transparency of one type: toward the centre or its target, point or area light. */
function shadowBranch(type: LightDescriptor): string {
  const { declarations, args } = texelArguments(type.layout);
  const list = args.join(', ');
  const target = type.shadowTarget ? `light_${type.name}ShadowTarget(q, ${list})` : 'center';
  const spread = `light_${type.name}ShadowSpread(q, ${list})`;
  const trace = type.shadowSpread
    ? `areaShadowTransparency(q, ${target}, ${spread})`
    : `shadowTransparency(q, ${target})`;
  // header.y: the light's height, for finite-height occluders.
  const heights = type.shadowSpread
    ? `heightAreaShadowTransparency(q, ${target}, ${spread}, header.y)`
    : `heightShadowTransparency(q, ${target}, header.y)`;
  // A point light traces toward its centre, known already: no texel reads.
  return `${type.shadowTarget || type.shadowSpread ? declarations : ''}
#ifdef OCCLUDER_HEIGHTS
      transparency = ${heights};
#else
      transparency = ${trace};
#endif`;
}

/**
 * The run of the pixel's light tile (view-space point `q`): `offset` and `count` into the light
 * list. The light and relief shaders both loop over it.
 */
export const tileRunChunk = /* glsl */ `ivec2 cell = clamp(ivec2(floor((q / u_viewSize + 0.5) * u_lightGrid)), ivec2(0), ivec2(int(u_lightGrid) - 1));
  vec2 run = texelFetch(u_lightTiles, cell, 0).rg;
  int offset = int(run.x);
  int count = int(run.y);`;

/**
 * Body head of the loop over a tile's run (index `i`): skips lights whose reach circle misses `q`,
 * then reads the light's header (`type`, `flags`); the type's branch reads its texels `L1…`.
 */
export const tileLightChunk = (stride: number) => /* glsl */ `int k = offset + i;
    vec4 entry = texelFetch(u_lightList, ivec2(k % ${LIGHT_TEXTURE_WIDTH}, k / ${LIGHT_TEXTURE_WIDTH}), 0);
    // Outside the circle that holds the light's reach it adds nothing: skip its data reads.
    if (entry.w >= 0.0 && distance(q, entry.yz) > entry.w) continue;
    int index = int(entry.x);
    int base = index * ${stride};
    vec4 header = lightTexel(base); // type + fade / 2, height, reach, flags
    int type = int(header.x);
    int flags = int(header.w);`;

/**
 * Light data reads, the reach window and the falloff reach (the GLSL twins of lights/reach.ts),
 * shared by the light pass, relief shading and light types that window themselves (LineLight).
 * Their names do not start with `light`, so light snippets call them unrenamed.
 */
export const lightDataChunk = /* glsl */ `
vec4 lightTexel(int k) { return texelFetch(u_lightData, ivec2(k % ${LIGHT_TEXTURE_WIDTH}, k / ${LIGHT_TEXTURE_WIDTH}), 0); }
// Window at the reach: 1: 1 − smoothstep(0.8 R, R, d) (falloff tail below an 8-bit step); 2:
// three.js's range window (1 − (d / R)⁴)²; 0: none.
float reachWindow(float d, float reach, int kind) {
  if (kind == 1) return 1.0 - smoothstep(0.8 * reach, reach, d);
  if (kind == 2) { float x = d / reach; x *= x; float w = clamp(1.0 - x * x, 0.0, 1.0); return w * w; }
  return 1.0;
}
// sdf-2d's falloff colour / (d / intensity + 1)² drops below an 8-bit step here (falloffReach).
float falloffReach(vec3 color, float intensity) {
  float peak = max(color.r, max(color.g, color.b));
  return intensity * (sqrt(max(peak, 0.0) / ${INVISIBLE_LEVEL.toExponential(6)}) - 1.0);
}
`;

/** The light types' GLSL, renamed per type (radiance, shadow target, spread). */
export const lightSnippets = (types: readonly LightDescriptor[]) =>
  types
    .map((t) => renameSnippet(`${t.glsl}\n${t.shadowTarget ?? ''}\n${t.shadowSpread ?? ''}`, 'light', t.name))
    .join('\n');

/**
 * Light pass, run at reduced resolution (the traces are most of a frame's cost and soft light is
 * smooth). Each texel reads its tile's run of the light list (CPU-binned: only lights that reach
 * the tile) and sums every light's radiance with and without the soft-shadow trace into two
 * attachments; shading then reads two texels per pixel whatever the number of lights. Light
 * parameters live in a float texture, so the count is not bounded by uniforms. Texels just inside
 * an object trace from just outside its nearest edge, so bilinear upsampling has no halo.
 */
export function lightFragmentShader(
  types: readonly LightDescriptor[],
  byteField: boolean,
  /** Type indices the program handles (the frame's lights use no other): default all. */
  present: readonly number[] = types.map((_, i) => i),
): string {
  const stride = lightStride(types);
  const snippets = lightSnippets(present.map((i) => types[i]!));
  return /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
in vec2 vUv;
uniform sampler2D u_distanceField;
uniform vec2 u_fieldUvScale; // used part of the (growing) field texture
uniform vec2 u_fieldUvClamp; // last texel centre of that part
uniform float u_fieldUnscale;
uniform float u_inverted;
uniform vec2 u_viewSize;
uniform float u_texelWorld; // world size of one light texel
uniform sampler2D u_lightData; // RGBA32F, ${stride} texels per light
uniform sampler2D u_lightList; // RGBA32F (index, bound centre, bound radius), one run per tile
uniform sampler2D u_lightTiles; // RG32F (offset, count) per finest tile
uniform float u_lightGrid; // finest tiles per side
layout(location = 0) out vec4 outShadowed;
layout(location = 1) out vec4 outUnshadowed;
${storageChunk(byteField)}
float field(vec2 p) {
  vec2 uv = min((p / u_viewSize + 0.5) * u_fieldUvScale, u_fieldUvClamp);
  return sdfDecodeField(texture(u_distanceField, uv).r);
}
${shadowChunk}
${heightShadowChunk}
${lightDataChunk}
${snippets}

/** Weak lights (per channel) are not worth a shadow trace. */
#define WEAK 0.002

void main() {
  vec2 q = (vUv - 0.5) * u_viewSize;
  float d = field(q);
  // Deep inside, only the unshadowed sum is ever read (light penetration).
  bool deep = -d > 2.0 * u_texelWorld;
  if (d < 0.0 && !deep) {
    vec2 e = vec2(u_texelWorld, 0.0);
    vec2 g = vec2(field(q + e.xy) - field(q - e.xy), field(q + e.yx) - field(q - e.yx));
    q += normalize(g + 1e-6) * (-d + 0.5 * u_texelWorld);
  }
  // The tile of the (moved) point: its run lists every light that reaches it.
  ${tileRunChunk}
  vec3 shadowed = vec3(0.0);
  vec3 unshadowed = vec3(0.0);
  for (int i = 0; i < count; i++) {
    ${tileLightChunk(stride)}
    vec3 radiance = vec3(0.0);
    vec2 center = vec2(0.0);
    ${dispatch(types, present, radianceBranch)}
    radiance *= 2.0 * fract(header.x) * reachWindow(distance(q, center), header.z, (flags >> 1) & 3);
    unshadowed += radiance;
    bool traced = (flags & 1) == 1 && !deep && max(radiance.r, max(radiance.g, radiance.b)) >= WEAK;
    float transparency = 1.0;
    if (traced) {
      ${dispatch(types, present, shadowBranch)}
    }
    shadowed += radiance * transparency;
  }
  outShadowed = sdfEncodeLight(shadowed);
  outUnshadowed = sdfEncodeLight(unshadowed);
}
`;
}
