import type { ShapeDescriptor } from '../drawables/descriptor.js';
import { emissionCodecGlsl, emitterGlsl } from './emission-glsl.js';
import { renameSnippet, unpackArguments } from './pack-glsl.js';

/** One type's share of a distance-shader variant. */
export interface VariantPart {
  readonly type: ShapeDescriptor;
  readonly count: number;
}

/** Texels per row of the object texture (a power of two: the shaders index it with shifts). */
export const OBJECT_TEXTURE_WIDTH = 1024;
const OBJECT_ROW_SHIFT = Math.log2(OBJECT_TEXTURE_WIDTH);

/** Header texels of a tile's block: one object count per variant part, four per texel. */
export const headerTexels = (parts: number) => Math.ceil(parts / 4);

const objectFetch = /* glsl */ `
uniform highp sampler2D u_objects;
vec4 sdfObject(int i) {
  return texelFetch(u_objects, ivec2(i & ${OBJECT_TEXTURE_WIDTH - 1}, i >> ${OBJECT_ROW_SHIFT}), 0);
}
`;

const partVarying = (k: number) => `vPart${k}`;

/**
 * Vertex shader of the instanced tile draws: one instance per tile (or chunk of an over-full
 * tile), a quad over `a_rect` (NDC of the field's viewport, cut on texel edges so neighbours
 * never overlap). `a_block` is the first texel of the tile's block in the object texture and its
 * solid flag; the block starts with the parts' object counts, then each part's objects. Each part
 * reaches the fragment shader as a flat (first texel, count). `vPos` is view-space world units
 * (world minus the view centre), as the full-screen draws had it.
 */
export function tileVertexShader(parts: readonly VariantPart[]): string {
  const header = headerTexels(parts.length);
  const lines = parts.map((p, k) => {
    const count = `int(h${k >> 2}.${'xyzw'[k & 3]})`;
    return `${partVarying(k)} = ivec2(next, ${count});
  next += ${count} * ${p.type.slots};`;
  });
  return /* glsl */ `
precision highp float;
precision highp int;
in vec3 position;
in vec4 a_rect;
in vec2 a_block;
uniform vec2 u_viewSize;
${objectFetch}
out vec2 vPos;
flat out float vSolid;
${parts.map((_, k) => `flat out ivec2 ${partVarying(k)};`).join('\n')}
void main() {
  vec2 ndc = mix(a_rect.xy, a_rect.zw, position.xy);
  vPos = ndc * 0.5 * u_viewSize;
  vSolid = a_block.y;
  int start = int(a_block.x);
  ${Array.from({ length: header }, (_, i) => `vec4 h${i} = sdfObject(start + ${i});`).join('\n  ')}
  int next = start + ${header};
  ${lines.join('\n  ')}
  gl_Position = vec4(ndc, 0.0, 1.0);
}
`;
}

/** Byte fields store t = d / (|d| + K) with K = this × the clamp distance. */
export const BYTE_FIELD_KNEE = 0.125;

function loop(part: VariantPart, index: number): string {
  const { type, count } = part;
  const { declarations, args } = unpackArguments('sdfObject', type.layout);
  const v = partVarying(index);
  const head = `for (int i = 0; i < ${count}; i++) {
    if (i >= ${v}.y) break;
    int b = ${v}.x + i * ${type.slots};
    ${declarations}
    float di = sdf_${type.name}(p, ${args.join(', ')});`;
  const combine = type.combine;
  if (combine === 'union') {
    return `{
  ${head}
    if (di < d) { d = di; color = sdfObject(b); SDF_UNBLEND }
  }
}`;
  }
  if (combine === 'inverted') {
    return `{
  float m = 1e30; vec4 mc = vec4(0.0);
  ${head}
    if (di < m) { m = di; mc = sdfObject(b); }
  }
  if (-m < d) { d = -m; color = mc; SDF_UNBLEND }
}`;
  }
  const k = combine.smoothing.toFixed(6);
  return `{
  float sum = 0.0; vec4 csum = vec4(0.0); vec2 asum = vec2(0.0); vec3 esum = vec3(0.0);
  ${head}
    float w = exp2(-di / ${k});
    vec4 c0 = sdfObject(b);
    sum += w; csum += w * sdfColor(c0);
    asum += w * vec2(sdfReliefWidth(c0), sdfHeightCode(c0));
    SDF_BLEND_EMISSION(esum, w, c0)
  }
  // The blend is packed again (RGB to 8 bits, as the colour target stores it) with its members'
  // mean relief width and height; GI: its emission is the members' blended emission too.
  if (sum > 0.0) { float ds = -${k} * log2(sum); if (ds < d) { d = ds; color = sdfPackColor(csum / sum, asum / sum); SDF_BLENDED(esum / sum) } }
}`;
}

/**
 * Fragment shader of one distance variant: evaluates the tile's objects, writes the nearest
 * object's colour to attachment 0 and the clamped distance to attachment 1, and the distance as
 * depth so over-full tiles can be drawn in chunks combined by the depth test (min).
 */
export function distanceFragmentShader(
  parts: readonly VariantPart[],
  byteField = false,
  emission = false,
): string {
  const textures = new Set<string>();
  for (const { type } of parts) for (const t of type.textures) textures.add(t);
  const declarations = parts
    .map(
      ({ type }, k) => `flat in ivec2 ${partVarying(k)};
${renameSnippet(type.glsl, 'sdf', type.name)}`,
    )
    .join('\n');
  return /* glsl */ `
precision highp float;
precision highp int;
in vec2 vPos;
flat in float vSolid;
${objectFetch}
uniform float u_clamp;
uniform float u_fieldScale;
uniform vec4 u_solidColor;
uniform vec2 u_viewCenter;
uniform sampler2D u_palette;
uniform float u_paletteSize;
uniform float u_reliefSign; // −1 in an inverted world: solid is where the field is positive
${[...textures].map((t) => `uniform sampler2D ${t};`).join('\n')}
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outDistance;
layout(location = 2) out vec4 outRelief;
${emission ? `#define SDF_EMISSION\nlayout(location = 3) out vec4 outEmission;\n${emitterGlsl}\n${emissionCodecGlsl}` : ''}
#ifdef SDF_EMISSION
// A smooth union's blend has no emitter entry of its own: its emission is kept aside until a
// nearer object replaces the blend.
#define SDF_UNBLEND blended = false;
#define SDF_BLEND_EMISSION(sum, w, c) sum += (w) * sdfEmission(sdfEmitterOf(c));
#define SDF_BLENDED(e) blended = true; blendEmission = (e);
#else
#define SDF_UNBLEND
#define SDF_BLEND_EMISSION(sum, w, c)
#define SDF_BLENDED(e)
#endif

vec2 worldPosition(vec2 p) { return p + u_viewCenter; }
// Slot 0 of an object: (RGB as r + 256 g + 65536 b in bytes | palette index, opacity | −1, relief width, height | −1).
vec4 sdfColor(vec4 c) {
#ifdef SDF_EMISSION
  c = sdfStripEmitter(c);
#endif
  if (c.y < 0.0) return texture(u_palette, vec2((c.x + 0.5) / u_paletteSize, 0.5));
  float g = floor(c.x / 256.0);
  return vec4(c.x - 256.0 * g, g - 256.0 * floor(g / 256.0), floor(c.x / 65536.0), 255.0 * c.y) / 255.0;
}
// Occluder height h stored as h / (h + clamp): 1 is infinitely tall (packed −1).
float sdfHeightCode(vec4 c) { return c.w < 0.0 ? 1.0 : c.w / (c.w + u_clamp); }
// A dome without a known inner radius (width −1) rises over the clamp distance.
float sdfReliefWidth(vec4 c) { return c.z < 0.0 ? u_clamp : c.z; }
vec4 sdfPackColor(vec4 rgba, vec2 widthAndCode) {
  vec3 b = floor(clamp(rgba.rgb, 0.0, 1.0) * 255.0 + 0.5);
  float e = widthAndCode.y;
  float h = e > 0.9997 ? -1.0 : u_clamp * e / (1.0 - e);
  return vec4(b.r + 256.0 * b.g + 65536.0 * b.b, rgba.a, widthAndCode.x, h);
}
${declarations}

void main() {
  vec2 p = vPos;
  float d = vSolid > 0.5 ? -u_clamp : u_clamp;
  // Colours stay packed (palette index or RGBA) until the nearest object is known: one look-up per pixel.
  // Far from everything the field is the clamp value and the colour the wall colour (inverted worlds).
  vec4 color = u_solidColor;
#ifdef SDF_EMISSION
  bool blended = false;
  vec3 blendEmission = vec3(0.0);
#endif
  ${parts.map(loop).join('\n  ')}
#ifdef SDF_EMISSION
  // GI: the nearest object's radiance, carried in its packed opacity (see EmitterTable), or the
  // blend's when a smooth union was nearest.
  outEmission = sdfEncodeEmission(blended ? blendEmission : sdfEmission(sdfEmitterOf(color)));
  color = sdfStripEmitter(color);
#endif
  outColor = sdfColor(color);
  // Relief: the height profile z = √(x (2W − x)) by the depth x below the edge (unclamped, so domes
  // deeper than the clamp stay round), stored as the sag W − z (finest near the top, where the
  // slope is small) plus a 0/1 weight for "has a relief", so shading can tell none from a flat top,
  // and the nearest shape's occluder height for the shadow traces.
  float reliefW = sdfReliefWidth(color);
  float x = clamp(-u_reliefSign * d, 0.0, reliefW);
  float sag = reliefW - sqrt(x * (2.0 * reliefW - x));
  d = clamp(d, -u_clamp, u_clamp);
  ${
    byteField
      ? `// 8-bit field: t = d / (|d| + K), K = clamp / 8: linear, so finely resolved and filtered
  // correctly, near edges; coarser far away, where only shadow rays read it.
  float knee = ${BYTE_FIELD_KNEE.toFixed(6)} * u_clamp;
  outDistance = vec4(0.5 + 0.5 * d / (abs(d) + knee), 0.0, 0.0, 1.0);
  outRelief = vec4(0.5 + 0.5 * sag / (sag + knee), step(1e-6, reliefW), sdfHeightCode(color), 1.0);`
      : `outDistance = vec4(d * u_fieldScale, 0.0, 0.0, 1.0);
  outRelief = vec4(sag * u_fieldScale, step(1e-6, reliefW), sdfHeightCode(color), 1.0);`
  }
  gl_FragDepth = 0.5 + 0.5 * d / u_clamp;
}
`;
}
