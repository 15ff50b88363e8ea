import type { ShapeDescriptor } from '../drawables/descriptor.js';
import { emissionCodecGlsl, emitterGlsl } from '../gi/emitters.js';
import { renameSnippet, unpackArguments } from './pack-glsl.js';

/** One type's share of a distance-shader variant. */
export interface VariantPart {
  readonly type: ShapeDescriptor;
  readonly count: number;
}

/**
 * Vertex shader of the tile draws: three's full-screen triangle, cut to the tile by the scissor
 * rectangle; `vPos` is view-space world units (world minus the view centre).
 */
export const tileVertexShader = /* glsl */ `
precision highp float;
in vec3 position;
uniform vec2 u_viewSize;
out vec2 vPos;
void main() {
  vPos = position.xy * 0.5 * u_viewSize;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}
`;

/** Byte fields store t = d / (|d| + K) with K = this × the clamp distance. */
export const BYTE_FIELD_KNEE = 0.125;

/** Uniform name of a type's packed data and count. */
export const dataUniform = (t: ShapeDescriptor) => `u_${t.name}`;
export const countUniform = (t: ShapeDescriptor) => `u_${t.name}Count`;

function loop(part: VariantPart): string {
  const { type, count } = part;
  const arr = dataUniform(type);
  const { declarations, args } = unpackArguments(arr, type.layout);
  const head = `for (int i = 0; i < ${count}; i++) {
    if (i >= ${countUniform(type)}) break;
    int b = i * ${type.slots};
    ${declarations}
    float di = sdf_${type.name}(p, ${args.join(', ')});`;
  const combine = type.combine;
  if (combine === 'union') {
    return `{
  ${head}
    if (di < d) { d = di; color = ${arr}[b]; SDF_UNBLEND }
  }
}`;
  }
  if (combine === 'inverted') {
    return `{
  float m = 1e30; vec4 mc = vec4(0.0);
  ${head}
    if (di < m) { m = di; mc = ${arr}[b]; }
  }
  if (-m < d) { d = -m; color = mc; SDF_UNBLEND }
}`;
  }
  const k = combine.smoothing.toFixed(6);
  return `{
  float sum = 0.0; vec4 csum = vec4(0.0); vec2 asum = vec2(0.0); vec3 esum = vec3(0.0);
  ${head}
    float w = exp2(-di / ${k});
    sum += w; csum += w * sdfColor(${arr}[b]);
    asum += w * vec2(sdfReliefWidth(${arr}[b]), sdfHeightCode(${arr}[b]));
    SDF_BLEND_EMISSION(esum, w, ${arr}[b])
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
      ({ type, count }) => `uniform vec4 ${dataUniform(type)}[${count * type.slots}];
uniform int ${countUniform(type)};
${renameSnippet(type.glsl, 'sdf', type.name)}`,
    )
    .join('\n');
  return /* glsl */ `
precision highp float;
precision highp int;
in vec2 vPos;
uniform float u_clamp;
uniform float u_fieldScale;
uniform float u_solid;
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
  float d = u_solid > 0.5 ? -u_clamp : u_clamp;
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
