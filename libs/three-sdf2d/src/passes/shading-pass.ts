import {
  HalfFloatType,
  LinearFilter,
  UnsignedByteType,
  Vector2,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import type { FieldTextures, GiLight, LightSums } from '../frame.js';
import type { LightDescriptor } from '../lights/descriptor.js';
import { BlitMaterial } from '../materials/blit-material.js';
import { compileMaterials } from '../materials/compile.js';
import { type ShadingLook, ShadingMaterial } from '../materials/shading-material.js';
import { FullScreenPass } from './full-screen-pass.js';
import { growTo } from './grow.js';

/** Options of {@link ShadingPass}. */
export interface ShadingOptions {
  readonly types: readonly LightDescriptor[];
  /** 8-bit targets with companded values (no float render targets). @defaultValue false */
  readonly byteField?: boolean;
}

/** Settings the shading reads each frame. */
export interface ShadingSettings extends ShadingLook {
  readonly dithering: boolean;
}

/** One frame's input of {@link ShadingPass.render}. */
export interface ShadingInput {
  readonly field: FieldTextures;
  readonly lightSums: LightSums;
  /** The GI light (null: GI off this frame). */
  readonly gi: GiLight | null;
  readonly settings: ShadingSettings;
  /** World width of the view (antialiasing works in world units per pixel). */
  readonly viewWidth: number;
  /** Output size in pixels, and the lighting resolution relative to it (≤ 1). */
  readonly outputWidth: number;
  readonly outputHeight: number;
  readonly scale: number;
  /** Encode linear → sRGB at the end (canvas output). */
  readonly encodeSrgb: boolean;
}

/**
 * The last stage: shades the field with the light sums (and the GI light) at lighting
 * resolution; its cost does not depend on the number of lights. Below output resolution it
 * renders into a growing target that a blit upscales (which also encodes and dithers).
 */
export class ShadingPass extends FullScreenPass {
  readonly lowResolution: WebGLRenderTarget;
  /** Texels in use of the low-resolution target. */
  readonly used = new Vector2(1, 1);
  /** Resolution the shading ran at in the last frame. */
  readonly shadingSize = new Vector2(1, 1);
  private readonly shading: ShadingMaterial;
  private readonly blit = new BlitMaterial();
  private readonly lowSize = new Vector2();

  constructor(options: ShadingOptions) {
    super('three-sdf2d.shading');
    const byteField = options.byteField ?? false;
    this.shading = new ShadingMaterial({ byteField, types: options.types });
    this.lowResolution = new WebGLRenderTarget(1, 1, {
      depthBuffer: false,
      type: byteField ? UnsignedByteType : HalfFloatType,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.lowResolution.texture.name = 'three-sdf2d.lights';
  }

  compile(renderer: WebGLRenderer): Promise<unknown> {
    return compileMaterials(renderer, [this.shading, this.blit], null);
  }

  /** Shades into `output` (null: the canvas). */
  render(renderer: WebGLRenderer, input: ShadingInput, output: WebGLRenderTarget | null): void {
    const s = input.settings;
    this.begin();
    const shading = this.shading;
    shading.setLights(input.lightSums.table);
    shading.setField(input.field);
    shading.setLook(s);
    shading.setLightSums(input.lightSums);
    shading.setGlobalIllumination(input.gi, input.field.emission);
    const eightBit = output ? output.texture.type === UnsignedByteType : true;
    const dither = s.dithering && eightBit;
    if (input.scale >= 0.999) {
      shading.pixelSize = input.viewWidth / input.outputWidth;
      shading.encodeSrgb = input.encodeSrgb;
      shading.dither = dither;
      renderer.setRenderTarget(output);
      this.draw(renderer, shading);
      this.shadingSize.set(input.outputWidth, input.outputHeight);
      return;
    }
    const [w, h] = lightingSize(input.outputWidth, input.outputHeight, input.scale);
    growTo(this.lowResolution, this.used, w, h);
    shading.pixelSize = input.viewWidth / this.used.x;
    shading.encodeSrgb = false;
    shading.dither = false;
    renderer.setRenderTarget(this.lowResolution);
    this.draw(renderer, shading);
    this.lowSize.set(this.lowResolution.width, this.lowResolution.height);
    this.blit.setSource(this.lowResolution.texture, this.used, this.lowSize);
    this.blit.encodeSrgb = input.encodeSrgb;
    this.blit.dither = dither;
    renderer.setRenderTarget(output);
    this.draw(renderer, this.blit);
    this.shadingSize.copy(this.used);
  }

  override dispose(): void {
    super.dispose();
    this.shading.dispose();
    this.blit.dispose();
    this.lowResolution.dispose();
  }
}

const sizeOut: [number, number] = [1, 1];

/** The lighting resolution for an output size and scale (the output itself at scale ≥ 0.999). */
export function lightingSize(width: number, height: number, scale: number): readonly [number, number] {
  const direct = scale >= 0.999;
  sizeOut[0] = direct ? width : Math.max(1, Math.round(width * scale));
  sizeOut[1] = direct ? height : Math.max(1, Math.round(height * scale));
  return sizeOut;
}
