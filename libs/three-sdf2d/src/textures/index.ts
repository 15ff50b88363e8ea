// Textures shape types sample (noise for walls and polygons); re-exported from the package root.
export { createValueNoiseTexture } from './cpu-textures.js';
export { createNoiseTexture, type NoiseTexture, type NoiseTextureOptions } from './noise-texture.js';
