import type { LightDescriptor } from './descriptor.js';

/** Width in texels of the light data and light list textures (rows hold this many). */
export const LIGHT_TEXTURE_WIDTH = 1024;

/** Texels per light in the data texture: the header plus the largest type's properties. */
export const lightStride = (types: readonly LightDescriptor[]) => Math.max(1, ...types.map((t) => t.slots));
