import type { ShapeDescriptor } from '../drawables/descriptor.js';
import { emitterGlsl } from '../gi/emitters.js';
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
    if (di < d) { d = di; color = ${arr}[b]; }
  }
}`;
  }
  if (combine === 'inverted') {
    return `{
  float m = 1e30; vec4 mc = vec4(0.0);
  ${head}
    if (di < m) { m = di; mc = ${arr}[b]; }
  }
  if (-m < d) { d = -m; color = mc; }
}`;
  }
  const k = combine.smoothing.toFixed(6);
  return `{
  float sum = 0.0; vec4 csum = vec4(0.0);
  ${head}
    float w = exp2(-di / ${k});
    sum += w; csum += w * sdfColor(${arr}[b]);
  }
  // Blended colours are already resolved: mark them with alpha + 2 so the final resolve keeps them.
  if (sum > 0.0) { float ds = -${k} * log2(sum); if (ds < d) { d = ds; color = csum / sum; color.a += 2.0; } }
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
${[...textures].map((t) => `uniform sampler2D ${t};`).join('\n')}
layout(location = 0) out vec4 outColor;
layout(location = 1) out vec4 outDistance;
${emission ? `#define SDF_EMISSION\nlayout(location = 2) out vec4 outEmission;\n${emitterGlsl}` : ''}

vec2 worldPosition(vec2 p) { return p + u_viewCenter; }
vec4 sdfColor(vec4 c) {
#ifdef SDF_EMISSION
  c = sdfStripEmitter(c);
#endif
  return c.a < 0.0 ? texture(u_palette, vec2((c.r + 0.5) / u_paletteSize, 0.5)) : c;
}
${declarations}

void main() {
  vec2 p = vPos;
  float d = u_solid > 0.5 ? -u_clamp : u_clamp;
  // Colours stay packed (palette index or RGBA) until the nearest object is known: one look-up per pixel.
  // Far from everything the field is the clamp value and the colour the wall colour (inverted worlds).
  vec4 color = u_solidColor;
  ${parts.map(loop).join('\n  ')}
  d = clamp(d, -u_clamp, u_clamp);
#ifdef SDF_EMISSION
  // GI: the nearest object's radiance, carried in its colour's alpha (see EmitterTable).
  outEmission = vec4(sdfEmission(sdfEmitterOf(color)), 1.0);
  color = sdfStripEmitter(color);
#endif
  outColor = color.a > 1.5 ? vec4(color.rgb, color.a - 2.0) : sdfColor(color);
  ${
    byteField
      ? `// 8-bit field: t = d / (|d| + K), K = clamp / 8: linear, so finely resolved and filtered
  // correctly, near edges; coarser far away, where only shadow rays read it.
  outDistance = vec4(0.5 + 0.5 * d / (abs(d) + ${BYTE_FIELD_KNEE.toFixed(6)} * u_clamp), 0.0, 0.0, 1.0);`
      : 'outDistance = vec4(d * u_fieldScale, 0.0, 0.0, 1.0);'
  }
  gl_FragDepth = 0.5 + 0.5 * d / u_clamp;
}
`;
}
