import {
  type Color,
  DataTexture,
  FloatType,
  LinearFilter,
  NearestFilter,
  RepeatWrapping,
  RGBAFormat,
  UnsignedByteType,
} from 'three';

/** A 1-pixel-high float texture holding the palette (linear RGBA). */
export function createPaletteTexture(size: number): DataTexture {
  const texture = new DataTexture(new Float32Array(size * 4), size, 1, RGBAFormat, FloatType);
  texture.minFilter = NearestFilter;
  texture.magFilter = NearestFilter;
  texture.name = 'three-sdf2d.palette';
  texture.needsUpdate = true;
  return texture;
}

/** Copies `colors` into the palette texture; flags an upload only when a value changed. */
export function updatePalette(texture: DataTexture, colors: readonly Color[]): boolean {
  const data = texture.image.data as Float32Array;
  const size = data.length / 4;
  let changed = false;
  for (let i = 0; i < size; i++) {
    const c = colors[i];
    const r = c ? c.r : 0;
    const g = c ? c.g : 0;
    const b = c ? c.b : 0;
    const o = i * 4;
    if (data[o] !== r || data[o + 1] !== g || data[o + 2] !== b || data[o + 3] !== 1) {
      data[o] = r;
      data[o + 1] = g;
      data[o + 2] = b;
      data[o + 3] = 1;
      changed = true;
    }
  }
  if (changed) texture.needsUpdate = true;
  return changed;
}

/**
 * A tileable value-noise texture (red channel, 0–1), generated on the CPU with a fixed seed.
 * Used for `noiseTexture` when the user supplies none (the runtime module offers GPU noise).
 */
export function createValueNoiseTexture(size = 256, cells = 16): DataTexture {
  let seed = 1234567;
  const random = () => {
    seed = (seed * 1103515245 + 12345) & 0x7fffffff;
    return seed / 0x7fffffff;
  };
  const lattice = new Float32Array(cells * cells).map(random);
  const at = (x: number, y: number) => lattice[((y + cells) % cells) * cells + ((x + cells) % cells)]!;
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const fx = (x / size) * cells;
      const fy = (y / size) * cells;
      const ix = Math.floor(fx);
      const iy = Math.floor(fy);
      const tx = fx - ix;
      const ty = fy - iy;
      const sx = tx * tx * (3 - 2 * tx);
      const sy = ty * ty * (3 - 2 * ty);
      const top = at(ix, iy) * (1 - sx) + at(ix + 1, iy) * sx;
      const bottom = at(ix, iy + 1) * (1 - sx) + at(ix + 1, iy + 1) * sx;
      const v = Math.round((top * (1 - sy) + bottom * sy) * 255);
      const o = (y * size + x) * 4;
      data[o] = v;
      data[o + 1] = v;
      data[o + 2] = v;
      data[o + 3] = 255;
    }
  }
  const texture = new DataTexture(data, size, size, RGBAFormat, UnsignedByteType);
  texture.wrapS = RepeatWrapping;
  texture.wrapT = RepeatWrapping;
  texture.minFilter = LinearFilter;
  texture.magFilter = LinearFilter;
  texture.name = 'three-sdf2d.valueNoise';
  texture.needsUpdate = true;
  return texture;
}
