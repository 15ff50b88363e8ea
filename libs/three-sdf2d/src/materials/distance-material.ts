import { GLSL3, type IUniform, RawShaderMaterial, type Texture, Vector2, Vector4 } from 'three';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import {
  countUniform,
  dataUniform,
  distanceFragmentShader,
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
  readonly u_solid = { value: 0 };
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

  /** The tile starts from solid wall (inside an inverted world) instead of empty space. */
  set solid(value: boolean) {
    this.u_solid.value = value ? 1 : 0;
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

/** One type's object data inside a variant. */
interface TypeSlot {
  readonly type: ShapeDescriptor;
  readonly data: Float32Array;
  readonly count: IUniform<number>;
}

/**
 * The distance program of one variant: up to `counts[t]` objects of each shape type per tile. It
 * owns its object arrays; callers fill them with {@link setObjects}.
 */
export class DistanceMaterial extends RawShaderMaterial {
  /** Maximum objects per type (aligned with the pass's type list). */
  readonly counts: readonly number[];
  private readonly slots: (TypeSlot | undefined)[];

  constructor(
    types: readonly ShapeDescriptor[],
    counts: readonly number[],
    frame: DistanceFrameUniforms,
    byteField: boolean,
    /** Also write the nearest object's emission to attachment 2 (GI mode). */
    emission = false,
  ) {
    const parts: VariantPart[] = [];
    const uniforms: Record<string, IUniform> = {
      u_clamp: frame.u_clamp,
      u_fieldScale: frame.u_fieldScale,
      u_viewCenter: frame.u_viewCenter,
      u_viewSize: frame.u_viewSize,
      u_palette: frame.u_palette,
      u_paletteSize: frame.u_paletteSize,
      u_solid: frame.u_solid,
      u_solidColor: frame.u_solidColor,
      ...(emission ? { u_emitters: frame.u_emitters } : {}),
      u_reliefSign: frame.u_reliefSign,
    };
    const slots = counts.map((count, t): TypeSlot | undefined => {
      const type = types[t]!;
      if (count <= 0) return undefined;
      parts.push({ type, count });
      const slot = { type, data: new Float32Array(count * type.slots * 4), count: { value: 0 } };
      uniforms[dataUniform(type)] = { value: slot.data };
      uniforms[countUniform(type)] = slot.count;
      for (const name of type.textures) uniforms[name] = frame.texture(name);
      return slot;
    });
    super({
      name: `three-sdf2d.distance[${parts.map((p) => `${p.type.name}:${p.count}`).join(',')}]`,
      glslVersion: GLSL3,
      vertexShader: tileVertexShader,
      fragmentShader: distanceFragmentShader(parts, byteField, emission),
      uniforms,
      depthTest: true,
      depthWrite: true,
    });
    this.counts = [...counts];
    this.slots = slots;
  }

  /**
   * Uploads objects `list` (indices into `packed`, the type's packed per-object blocks) of type
   * `t`; at most `counts[t]` of them.
   */
  setObjects(t: number, list: readonly number[], packed: Float32Array): void {
    const slot = this.slots[t];
    if (!slot) return;
    const stride = slot.type.slots * 4;
    const target = slot.data;
    for (let k = 0; k < list.length; k++) {
      const from = list[k]! * stride;
      const to = k * stride;
      for (let f = 0; f < stride; f++) target[to + f] = packed[from + f]!;
    }
    slot.count.value = list.length;
    // The same program may draw the next tile too: three re-uploads only when told.
    this.uniformsNeedUpdate = true;
  }
}
