import type { WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { ObjectTexture } from '../../src/passes/object-texture.js';
import { TileBatch } from '../../src/passes/tile-batch.js';
import { OBJECT_TEXTURE_WIDTH } from '../../src/shaders/distance-glsl.js';

/** A renderer that records the object texture's row uploads and the draws (no GL behind it). */
function fakeRenderer() {
  const rows: [number, number][] = [];
  let draws = 0;
  const gl = {
    TEXTURE_2D: 1,
    texSubImage2D: (_t: number, _l: number, _x: number, y: number, _w: number, h: number) =>
      rows.push([y, h]),
    pixelStorei: () => undefined,
  };
  const renderer = {
    initTexture: () => undefined,
    getContext: () => gl,
    properties: { get: () => ({ __webglTexture: {} }) },
    state: { bindTexture: () => undefined },
    render: () => draws++,
  };
  return { renderer: renderer as unknown as WebGLRenderer, rows, draws: () => draws };
}

/** Writes `texels` texels of value `v(i)` into a new frame of `objects`. */
function frame(objects: ObjectTexture, texels: number, v: (i: number) => number): void {
  objects.begin();
  const at = objects.reserve(texels);
  for (let i = 0; i < texels * 4; i++) objects.data[at * 4 + i] = v(i);
}

describe('ObjectTexture', () => {
  it('uploads everything once, then nothing for a static scene and only the changed row', () => {
    const f = fakeRenderer();
    const objects = new ObjectTexture(2);
    const texels = OBJECT_TEXTURE_WIDTH + 10;
    frame(objects, texels, (i) => i);
    objects.upload(f.renderer);
    expect(objects.uploadedBytes).toBe(objects.data.byteLength);
    frame(objects, texels, (i) => i);
    objects.upload(f.renderer);
    expect(objects.uploadedBytes).toBe(0);
    expect(f.rows).toEqual([]);
    // One texel of the second row changes: that row alone goes up.
    frame(objects, texels, (i) => (i === 4 * (OBJECT_TEXTURE_WIDTH + 3) ? -1 : i));
    objects.upload(f.renderer);
    expect(f.rows).toEqual([[1, 1]]);
    expect(objects.uploadedBytes).toBe(OBJECT_TEXTURE_WIDTH * 16);
  });

  it('reuses its arrays and texture frame after frame, and grows when a frame needs more', () => {
    const f = fakeRenderer();
    const objects = new ObjectTexture(1);
    frame(objects, 100, (i) => i);
    objects.upload(f.renderer);
    const { data, texture } = objects;
    for (let n = 0; n < 3; n++) {
      frame(objects, 100, (i) => i + n);
      objects.upload(f.renderer);
      expect(objects.data).toBe(data);
      expect(objects.texture).toBe(texture);
    }
    frame(objects, 3 * OBJECT_TEXTURE_WIDTH, (i) => i);
    expect(objects.data.length).toBe(4 * 4 * OBJECT_TEXTURE_WIDTH);
    expect(objects.texture).not.toBe(texture);
    // The first use after growing uploads the whole (new) texture.
    objects.upload(f.renderer);
    expect(objects.uploadedBytes).toBe(objects.data.byteLength);
  });
});

describe('TileBatch', () => {
  it('draws all its tiles in one call and uploads instances only when one changed', () => {
    const f = fakeRenderer();
    const batch = new TileBatch({} as never, 2);
    const tiles = (shift: number) => {
      batch.begin();
      for (let i = 0; i < 5; i++) batch.push(i / 7 + shift, 0.1, i / 7 + 0.1, 0.3, i * 3, i === 0);
      batch.draw(f.renderer);
    };
    tiles(0);
    expect(f.draws()).toBe(1);
    expect(batch.uploadedBytes).toBe(5 * 6 * 4);
    // The same float64 edges again: equal to their float32 copies, so nothing goes up.
    tiles(0);
    expect(batch.uploadedBytes).toBe(0);
    tiles(0.5);
    expect(batch.uploadedBytes).toBe(5 * 6 * 4);
    expect(f.draws()).toBe(3);
  });
});
