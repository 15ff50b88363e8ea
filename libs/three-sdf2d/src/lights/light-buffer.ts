import { DataTexture, FloatType, NearestFilter, type PixelFormat, RGBAFormat, RGFormat } from 'three';
import type { ViewTransform } from '../coordinates.js';
import { packProperties } from '../pack.js';
import type { Light, LightDescriptor } from './descriptor.js';
import { distanceToRect, lightFade } from './fade.js';
import { LightTiles } from './light-tiles.js';
import { LightReach } from './reach.js';
import { type Rect, reachMeetsRect, segmentRectDistance } from './reach-tests.js';
import { Snapshot } from './snapshot.js';
import { LIGHT_TEXTURE_WIDTH, lightStride } from './texture-layout.js';

/** What a frame's light upload needs from the settings. */
export interface LightBufferSettings {
  readonly lightCutoffDistance: number;
  readonly tileMultiplier: number;
  readonly lightBinning: boolean;
  readonly lightTileSplitThreshold: number;
  readonly maxLightTileSplits: number;
}

const REACH_KINDS: readonly LightReach['kind'][] = ['none', 'circle', 'cone', 'capsule', 'everywhere'];

function floatTexture(width: number, height: number, format: PixelFormat, channels: number, name: string) {
  const texture = new DataTexture(
    new Float32Array(width * height * channels),
    width,
    height,
    format,
    FloatType,
  );
  texture.minFilter = NearestFilter;
  texture.magFilter = NearestFilter;
  texture.generateMipmaps = false;
  texture.name = name;
  texture.needsUpdate = true;
  return texture;
}

/**
 * The frame's lights on the GPU: culled, faded and packed into a float data texture (any count,
 * any mix of types), plus the per-tile light lists of {@link LightTiles}. Textures grow by
 * doubling and are reused; nothing is allocated per frame once they are large enough.
 */
export class LightBuffer {
  /** RGBA32F, `stride` texels per light: header (type + fade / 2, height, reach, flags), then properties. */
  data: DataTexture;
  /** RGBA32F (light index, view-space centre and radius of a circle holding its reach), one run per leaf tile. */
  list: DataTexture;
  /** RG32F (offset, count) per finest tile. */
  tiles: DataTexture;
  readonly tiling = new LightTiles();
  readonly stride: number;
  /** Lights uploaded / culled (hidden lights are neither). */
  drawn = 0;
  culled = 0;
  /** Indices of the types the uploaded lights use, ascending (picks the light program). */
  readonly present: number[] = [];
  private readonly used: boolean[];
  private readonly reaches: LightReach[] = [];
  private readonly view: Rect = { x0: 0, y0: 0, x1: 0, y1: 0 };
  /** Last frame's packed light data, and its reaches with the tile options (what binning reads). */
  private readonly packed = new Snapshot();
  private readonly binned = new Snapshot();
  private binKey = new Float64Array(16);
  /** Frames whose lights were binned (not reused) since construction. */
  builds = 0;

  constructor(readonly types: readonly LightDescriptor[]) {
    this.stride = lightStride(types);
    this.used = types.map(() => false);
    this.data = floatTexture(LIGHT_TEXTURE_WIDTH, 1, RGBAFormat, 4, 'three-sdf2d.lightData');
    this.list = floatTexture(LIGHT_TEXTURE_WIDTH, 1, RGBAFormat, 4, 'three-sdf2d.lightList');
    this.tiles = floatTexture(1, 1, RGFormat, 2, 'three-sdf2d.lightTiles');
  }

  /** Culls, fades, packs and bins the lights for the view. */
  update(lights: Iterable<Light>, view: ViewTransform, s: LightBufferSettings): void {
    const v = this.view;
    v.x0 = view.bottomLeft.x;
    v.y0 = view.bottomLeft.y;
    v.x1 = v.x0 + view.size.x;
    v.y1 = v.y0 + view.size.y;
    let drawn = 0;
    let culled = 0;
    this.used.fill(false);
    for (const light of lights) {
      if (!light.visible) continue;
      const t = this.types.indexOf(light.descriptor);
      if (t < 0)
        throw new Error(
          `three-sdf2d: light type "${light.descriptor.name}" not given to the renderer (options.lights)`,
        );
      if (this.reaches.length <= drawn) this.reaches.push(new LightReach());
      const reach = this.reaches[drawn]!;
      light.descriptor.reach(light, reach);
      const away =
        reach.kind === 'capsule'
          ? segmentRectDistance(reach.x, reach.y, reach.x2, reach.y2, v)
          : distanceToRect(light.center.x, light.center.y, v.x0, v.y0, v.x1, v.y1);
      const fade = reach.anchored ? lightFade(away, s.lightCutoffDistance) : 1;
      if (fade <= 0 || !reachMeetsRect(reach, v)) {
        culled++;
        continue;
      }
      const base = drawn * this.stride * 4;
      this.ensureData(base + this.stride * 4);
      const out = this.data.image.data as Float32Array;
      // Type and fade (0 < fade ≤ 1) share a float, so the header has room for the height.
      out[base] = t + 0.5 * fade;
      out[base + 1] = Math.max(0, light.height);
      out[base + 2] = Number.isFinite(reach.radius) ? reach.radius : 0;
      out[base + 3] = (light.castShadows ? 1 : 0) | (reach.window << 1);
      packProperties(this.types[t]!.layout, light, view, out, base);
      this.used[t] = true;
      drawn++;
    }
    this.present.length = 0;
    for (let t = 0; t < this.used.length; t++) if (this.used[t]) this.present.push(t);
    this.drawn = drawn;
    this.culled = culled;
    const data = this.data.image.data as Float32Array;
    // A static set of lights uploads its data once.
    if (!this.packed.same(data, drawn * this.stride * 4)) this.data.needsUpdate = true;

    const binned = s.lightBinning;
    const n = binned ? Math.max(1, Math.round(s.tileMultiplier)) : 1;
    const maxSplits = binned ? s.maxLightTileSplits : 0;
    // The bins are a function of the reaches and the tile options: unchanged, they stand.
    if (this.binningUnchanged(drawn, n, s.lightTileSplitThreshold, maxSplits)) return;
    this.builds++;
    this.tiling.build(this.reaches, drawn, { area: v, n, splitAbove: s.lightTileSplitThreshold, maxSplits });
    this.upload();
  }

  /** Compares this frame's reaches and tile options with the last binned ones (and keeps them). */
  private binningUnchanged(drawn: number, n: number, splitAbove: number, maxSplits: number): boolean {
    const size = 7 + 10 * drawn;
    if (this.binKey.length < size) this.binKey = new Float64Array(2 * size);
    const k = this.binKey;
    const v = this.view;
    k[0] = v.x0;
    k[1] = v.y0;
    k[2] = v.x1;
    k[3] = v.y1;
    k[4] = n;
    k[5] = splitAbove;
    k[6] = maxSplits;
    for (let i = 0; i < drawn; i++) {
      const r = this.reaches[i]!;
      const o = 7 + 10 * i;
      k[o] = REACH_KINDS.indexOf(r.kind);
      k[o + 1] = r.x;
      k[o + 2] = r.y;
      k[o + 3] = r.x2;
      k[o + 4] = r.y2;
      k[o + 5] = r.radius;
      k[o + 6] = r.dx;
      k[o + 7] = r.dy;
      k[o + 8] = r.halfAngle;
      k[o + 9] = r.window;
    }
    return this.binned.same(k, size);
  }

  private upload(): void {
    const t = this.tiling;
    const rows = Math.max(1, Math.ceil(t.length / LIGHT_TEXTURE_WIDTH));
    if (this.list.image.height < rows) {
      this.list.dispose();
      this.list = floatTexture(
        LIGHT_TEXTURE_WIDTH,
        2 ** Math.ceil(Math.log2(rows)),
        RGBAFormat,
        4,
        'three-sdf2d.lightList',
      );
    }
    // Each entry: (light index, view-space centre and radius of a circle holding its reach; −1:
    // unbounded), so the shaders skip lights that miss a pixel with one read of the list.
    const out = this.list.image.data as Float32Array;
    const cx = 0.5 * (this.view.x0 + this.view.x1);
    const cy = 0.5 * (this.view.y0 + this.view.y1);
    for (let k = 0; k < t.length; k++) {
      const index = t.list[k]!;
      const r = this.reaches[index]!;
      const o = 4 * k;
      out[o] = index;
      if (r.kind === 'capsule') {
        out[o + 1] = 0.5 * (r.x + r.x2) - cx;
        out[o + 2] = 0.5 * (r.y + r.y2) - cy;
        out[o + 3] = r.radius + 0.5 * Math.hypot(r.x2 - r.x, r.y2 - r.y);
      } else {
        out[o + 1] = r.x - cx;
        out[o + 2] = r.y - cy;
        out[o + 3] = r.kind === 'everywhere' || !Number.isFinite(r.radius) ? -1 : r.radius;
      }
    }
    this.list.needsUpdate = true;
    if (this.tiles.image.width !== t.grid) {
      this.tiles.dispose();
      this.tiles = floatTexture(t.grid, t.grid, RGFormat, 2, 'three-sdf2d.lightTiles');
    }
    (this.tiles.image.data as Float32Array).set(t.header.subarray(0, t.grid * t.grid * 2));
    this.tiles.needsUpdate = true;
  }

  /** Grows the data texture (by doubling its rows) to hold `floats` floats. */
  private ensureData(floats: number): void {
    const rows = Math.ceil(floats / 4 / LIGHT_TEXTURE_WIDTH);
    if (this.data.image.height >= rows) return;
    const grown = floatTexture(
      LIGHT_TEXTURE_WIDTH,
      2 ** Math.ceil(Math.log2(rows)),
      RGBAFormat,
      4,
      'three-sdf2d.lightData',
    );
    (grown.image.data as Float32Array).set(this.data.image.data as Float32Array);
    this.data.dispose();
    this.data = grown;
  }

  dispose(): void {
    this.data.dispose();
    this.list.dispose();
    this.tiles.dispose();
  }
}
