import { GLSL3, type IUniform, RawShaderMaterial, type Texture, Vector2, Vector4 } from 'three';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import {
  distanceFragmentShader,
  headerTexels,
  tileVertexShader,
  type VariantPart,
} from '../shaders/distance-glsl.js';

/**
 * Uniforms every distance variant shares by reference: set once per frame (or per tile for
 * {@link solid}), whichever variant draws next sees them.
 */
export class DistanceFrameUniforms {
  readonly u_clamp = { value: 1 };
  readonly u_fieldScale = { value: 1 };
  readonly u_viewCenter = { value: new Vector2() };
  readonly u_viewSize = { value: new Vector2(1, 1) };
  readonly u_palette: IUniform<Texture | null> = { value: null };
  readonly u_paletteSize = { value: 256 };
  /** Every tile's object block of the frame (see {@link DistanceMaterial.writeBlock}). */
  readonly u_objects: IUniform<Texture | null> = { value: null };
  readonly u_solidColor = { value: new Vector4(1, 1, 1, 1) };
  /** GI: the frame's emitter table (only programs built with emission read it). */
  readonly u_emitters: IUniform<Texture | null> = { value: null };
  /** −1 in an inverted world (solid where the field is positive): relief depth is measured into solid. */
  readonly u_reliefSign = { value: 1 };
  private readonly textures = new Map<string, IUniform<Texture | null>>();

  /** Field clamp distance D in world units (also the depth range of chunk draws). */
  get clamp(): number {
    return this.u_clamp.value;
  }
  set clamp(value: number) {
    this.u_clamp.value = value;
  }

  /** Float fields store `d × fieldScale` (half floats keep their precision near 0). */
  get fieldScale(): number {
    return this.u_fieldScale.value;
  }
  set fieldScale(value: number) {
    this.u_fieldScale.value = value;
  }

  /** The world rectangle shown: its centre is the origin of view space (objects are packed so). */
  setViewArea(x0: number, y0: number, x1: number, y1: number): void {
    this.u_viewCenter.value.set(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    this.u_viewSize.value.set(x1 - x0, y1 - y0);
  }

  setPalette(texture: Texture, size: number): void {
    this.u_palette.value = texture;
    this.u_paletteSize.value = size;
  }

  /** Colour every tile starts from (solid walls, far field), packed like a shape colour. */
  setSolidColor(packed: ArrayLike<number>): void {
    this.u_solidColor.value.set(packed[0]!, packed[1]!, packed[2]!, packed[3]!);
  }

  /** Names of the `settings.textures` entries some registered shape type samples. */
  textureNames(): IterableIterator<string> {
    return this.textures.keys();
  }

  setTexture(name: string, texture: Texture): void {
    this.texture(name).value = texture;
  }

  /** The uniform for texture `name`, created on first use. */
  texture(name: string): IUniform<Texture | null> {
    let u = this.textures.get(name);
    if (!u) {
      u = { value: null };
      this.textures.set(name, u);
    }
    return u;
  }
}

/**
 * The distance program of one variant: up to `counts[t]` objects of each shape type per tile,
 * drawn as instanced tiles that read their objects from the frame's object texture.
 */
export class DistanceMaterial extends RawShaderMaterial {
  /** Maximum objects per type (aligned with the pass's type list). */
  readonly counts: readonly number[];
  /** Type indices of the variant's parts (types with a count), in block order. */
  readonly partTypes: readonly number[];
  /** Texels (vec4 slots) per object of each part. */
  readonly partSlots: readonly number[];
  /** Header texels at the start of each tile's block. */
  readonly header: number;

  constructor(
    types: readonly ShapeDescriptor[],
    counts: readonly number[],
    frame: DistanceFrameUniforms,
    byteField: boolean,
    /** Also write the nearest object's emission to attachment 2 (GI mode). */
    emission = false,
  ) {
    const parts: VariantPart[] = [];
    const partTypes: number[] = [];
    const uniforms: Record<string, IUniform> = {
      u_clamp: frame.u_clamp,
      u_fieldScale: frame.u_fieldScale,
      u_viewCenter: frame.u_viewCenter,
      u_viewSize: frame.u_viewSize,
      u_palette: frame.u_palette,
      u_paletteSize: frame.u_paletteSize,
      u_solidColor: frame.u_solidColor,
      u_objects: frame.u_objects,
      ...(emission ? { u_emitters: frame.u_emitters } : {}),
      u_reliefSign: frame.u_reliefSign,
    };
    counts.forEach((count, t) => {
      const type = types[t]!;
      if (count <= 0) return;
      parts.push({ type, count });
      partTypes.push(t);
      for (const name of type.textures) uniforms[name] = frame.texture(name);
    });
    super({
      name: `three-sdf2d.distance[${parts.map((p) => `${p.type.name}:${p.count}`).join(',')}]`,
      glslVersion: GLSL3,
      vertexShader: tileVertexShader(parts),
      fragmentShader: distanceFragmentShader(parts, byteField, emission),
      uniforms,
      depthTest: true,
      depthWrite: true,
    });
    this.counts = [...counts];
    this.partTypes = partTypes;
    this.partSlots = parts.map((p) => p.type.slots);
    this.header = headerTexels(parts.length);
  }

  /** Texels of a tile block holding `lists` (at most `counts[t]` objects of type `t`). */
  blockTexels(lists: ReadonlyArray<readonly number[]>): number {
    let n = this.header;
    for (let k = 0; k < this.partTypes.length; k++)
      n += (lists[this.partTypes[k]!]?.length ?? 0) * this.partSlots[k]!;
    return n;
  }

  /**
   * Writes one tile's block at float offset `at` of `out`: the parts' object counts, then the
   * objects `lists[t]` (indices into `packed[t]`, the type's packed per-object blocks).
   */
  writeBlock(
    out: Float32Array,
    at: number,
    lists: ReadonlyArray<readonly number[]>,
    packed: readonly Float32Array[],
  ): void {
    const headerEnd = at + this.header * 4;
    for (let f = at; f < headerEnd; f++) out[f] = 0;
    let to = headerEnd;
    for (let k = 0; k < this.partTypes.length; k++) {
      const t = this.partTypes[k]!;
      const list = lists[t] ?? [];
      out[at + k] = list.length;
      const stride = this.partSlots[k]! * 4;
      const source = packed[t]!;
      for (let i = 0; i < list.length; i++) {
        const from = list[i]! * stride;
        for (let f = 0; f < stride; f++) out[to + f] = source[from + f]!;
        to += stride;
      }
    }
  }
}
