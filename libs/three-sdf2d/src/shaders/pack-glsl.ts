import type { PropertyLayout } from '../drawables/descriptor.js';

const components = ['x', 'y', 'z', 'w'];

/** GLSL expression reading a float/vec2/vec3 at `offset` floats past slot `slot0` of object base `b`. */
function read(fetch: string, slot0: number, offset: number, width: 1 | 2 | 3): string {
  const slot = slot0 + Math.floor(offset / 4);
  const c = offset % 4;
  const swizzle = components.slice(c, c + width).join('');
  return `${fetch}(b + ${slot}).${swizzle}`;
}

/**
 * Declarations and argument list that unpack one object's properties, read slot by slot through
 * the GLSL function `fetch(int slot) → vec4` from base slot `b`. Slot 0 of every object is reserved
 * (colour for shapes, fade for lights).
 */
export function unpackArguments(
  fetch: string,
  layout: ReadonlyArray<PropertyLayout>,
): { declarations: string; args: string[] } {
  const lines: string[] = [];
  const args: string[] = [];
  for (const p of layout) {
    if (p.isArray) {
      const local = `a_${p.name}`;
      lines.push(`vec2 ${local}[${p.count}];`);
      for (let k = 0; k < p.count; k++)
        lines.push(`${local}[${k}] = ${read(fetch, 1, p.offset + 2 * k, 2)};`);
      args.push(local);
    } else if (p.kind === 'float') {
      args.push(read(fetch, 1, p.offset, 1));
    } else if (p.kind === 'color') {
      args.push(read(fetch, 1, p.offset, 3));
    } else {
      args.push(read(fetch, 1, p.offset, 2));
    }
  }
  return { declarations: lines.join('\n    '), args };
}

/** Renames `prefix…` identifiers of a snippet so several types can share one program. */
export function renameSnippet(glsl: string, prefix: 'sdf' | 'light', name: string): string {
  return glsl.replace(
    new RegExp(`\\b${prefix}(\\w*)`, 'g'),
    (_m, rest: string) => `${prefix}_${name}${rest}`,
  );
}

/** linear → sRGB and interleaved-gradient-noise dithering, shared by output shaders. */
export const outputChunk = /* glsl */ `
vec3 sdfLinearToSrgb(vec3 c) {
  return mix(c * 12.92, pow(c, vec3(0.41666)) * 1.055 - 0.055, step(vec3(0.0031308), c));
}
float sdfDitherNoise(vec2 fragCoord) {
  return fract(52.9829189 * fract(dot(fragCoord, vec2(0.06711056, 0.00583715))));
}
vec4 sdfEncodeOutput(vec4 c) {
  vec3 rgb = max(c.rgb, 0.0);
  if (u_encodeSrgb) rgb = sdfLinearToSrgb(rgb);
  // Triangular-ish ±1 LSB noise breaks the 8-bit steps of smooth light gradients.
  if (u_dither) rgb += (sdfDitherNoise(gl_FragCoord.xy) - 0.5) / 255.0;
  return vec4(rgb, c.a);
}
`;
