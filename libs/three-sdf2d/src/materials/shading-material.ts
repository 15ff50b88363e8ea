import { type Color, GLSL3, NormalBlending, RawShaderMaterial, type Texture, Vector2, Vector3 } from 'three';
import type { FieldTextures, GiLight, LightSums, LightTable } from '../frame.js';
import type { LightDescriptor } from '../lights/descriptor.js';
import { reliefChunk } from '../shaders/relief-glsl.js';
import { fullScreenVertexShader, shadingFragmentShader } from '../shaders/shading-glsl.js';
import { fieldReadUniforms, setFieldReadUniforms } from './field-uniforms.js';

/** Frame-constant look of the shading (from the renderer's settings). */
export interface ShadingLook {
  readonly ambientLight: Color;
  readonly backgroundColor: Color;
  readonly backgroundOpacity: number;
  readonly lightPenetrationRatio: number;
  readonly hemisphereLight: { readonly sky: Color; readonly ground: Color } | null;
}

/**
 * Shades the field with the light sums: background and objects lit by ambient light plus the sums,
 * light penetration, antialiased edges, output encoding and dithering. Owns its uniforms.
 */
export class ShadingMaterial extends RawShaderMaterial {
  private readonly u = {
    u_colorField: { value: null as Texture | null },
    ...fieldReadUniforms(),
    u_shadowed: { value: null as Texture | null },
    u_unshadowed: { value: null as Texture | null },
    u_lightUvScale: { value: new Vector2(1, 1) },
    u_lightUvClamp: { value: new Vector2(1, 1) },
    u_pixelSize: { value: 1 },
    u_ambient: { value: new Vector3() },
    u_background: { value: new Vector3(1, 1, 1) },
    u_backgroundOpacity: { value: 1 },
    u_penetration: { value: 0.75 },
    u_encodeSrgb: { value: false },
    u_dither: { value: false },
    u_sky: { value: new Vector3() },
    u_ground: { value: new Vector3() },
    u_fieldTexel: { value: new Vector2(1, 1) },
    u_fieldClamp: { value: 1 },
    u_gi: { value: null as Texture | null },
    u_giUvScale: { value: new Vector2(1, 1) },
    u_giIntensity: { value: 1 },
    u_emissionField: { value: null as Texture | null },
    u_reliefField: { value: null as Texture | null },
    u_reliefTexelUv: { value: new Vector2(1, 1) },
    u_reliefTexelWorld: { value: new Vector2(1, 1) },
    u_viewSize: { value: new Vector2(1, 1) },
    u_lightData: { value: null as Texture | null },
    u_lightList: { value: null as Texture | null },
    u_lightTiles: { value: null as Texture | null },
    u_lightGrid: { value: 1 },
  };

  constructor({
    byteField = false,
    types = [],
  }: {
    readonly byteField?: boolean;
    /** Light types in light-data order: relief shading evaluates them per pixel. */
    readonly types?: readonly LightDescriptor[];
  } = {}) {
    super({
      name: 'three-sdf2d.shading',
      glslVersion: GLSL3,
      vertexShader: fullScreenVertexShader,
      fragmentShader: shadingFragmentShader(byteField, reliefChunk(types)),
      depthTest: false,
      depthWrite: false,
      transparent: true,
      blending: NormalBlending,
    });
    this.uniforms = this.u;
  }

  setField(f: FieldTextures): void {
    const u = this.u;
    u.u_colorField.value = f.color;
    setFieldReadUniforms(u, f);
    u.u_fieldTexel.value.set(1 / f.size.x, 1 / f.size.y);
    u.u_fieldClamp.value = f.clampDistance;
    u.u_reliefField.value = f.relief;
    u.u_reliefTexelUv.value.set(1 / f.size.x, 1 / f.size.y);
    u.u_reliefTexelWorld.value.set(f.viewSize.x / f.used.x, f.viewSize.y / f.used.y);
    u.u_viewSize.value.copy(f.viewSize);
    // A define, so scenes without relief shapes pay nothing; it flips (and recompiles) with them.
    this.toggle('RELIEF', f.hasRelief);
  }

  /** The frame's light data and per-tile lists (relief shading reads them). */
  setLights(buffer: LightTable): void {
    this.u.u_lightData.value = buffer.data;
    this.u.u_lightList.value = buffer.list;
    this.u.u_lightTiles.value = buffer.tiles;
    this.u.u_lightGrid.value = buffer.tiling.grid;
  }

  private toggle(define: string, on: boolean): void {
    if (on === define in this.defines) return;
    if (on) this.defines[define] = '';
    else delete this.defines[define];
    this.needsUpdate = true;
  }

  setLightSums(l: LightSums): void {
    const u = this.u;
    u.u_shadowed.value = l.shadowed;
    u.u_unshadowed.value = l.unshadowed;
    u.u_lightUvScale.value.set(l.used.x / l.size.x, l.used.y / l.size.y);
    u.u_lightUvClamp.value.set((l.used.x - 0.5) / l.size.x, (l.used.y - 0.5) / l.size.y);
  }

  setLook(look: ShadingLook): void {
    const u = this.u;
    const a = look.ambientLight;
    const b = look.backgroundColor;
    u.u_ambient.value.set(a.r, a.g, a.b);
    u.u_background.value.set(b.r, b.g, b.b);
    u.u_backgroundOpacity.value = look.backgroundOpacity;
    u.u_penetration.value = look.lightPenetrationRatio;
    const h = look.hemisphereLight;
    // A define, so the gradient reads cost nothing when off; flipping it recompiles once.
    this.toggle('HEMISPHERE', h !== null);
    if (h) {
      u.u_sky.value.set(h.sky.r, h.sky.g, h.sky.b);
      u.u_ground.value.set(h.ground.r, h.ground.g, h.ground.b);
    }
  }

  /** Adds GI light and the field's emission (null: direct light only). Toggling recompiles once. */
  setGlobalIllumination(gi: GiLight | null, emission: Texture | null): void {
    const on = gi !== null && emission !== null;
    if (on !== 'GI' in this.defines) {
      if (on) this.defines['GI'] = '';
      else delete this.defines['GI'];
      this.needsUpdate = true;
    }
    if (!gi || !emission) return;
    this.u.u_gi.value = gi.texture;
    this.u.u_giUvScale.value.copy(gi.uvScale);
    this.u.u_giIntensity.value = gi.intensity;
    this.u.u_emissionField.value = emission;
  }

  /** World size of one output pixel (the antialiasing ramp's width). */
  set pixelSize(size: number) {
    this.u.u_pixelSize.value = size;
  }
  /** Encode linear → sRGB (canvas output only). */
  set encodeSrgb(on: boolean) {
    this.u.u_encodeSrgb.value = on;
  }
  /** ±1 LSB dithering (8-bit output). */
  set dither(on: boolean) {
    this.u.u_dither.value = on;
  }
}
