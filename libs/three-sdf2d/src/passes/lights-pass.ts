import {
  Color,
  HalfFloatType,
  LinearFilter,
  type ShaderMaterial,
  type Texture,
  UnsignedByteType,
  Vector2,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import type { ViewTransform } from '../coordinates.js';
import type { GiLight } from '../gi/gi-pass.js';
import type { Light, LightDescriptor } from '../lights/descriptor.js';
import { LightBuffer, type LightBufferSettings } from '../lights/light-buffer.js';
import { BlitMaterial } from '../materials/blit-material.js';
import type { FieldTextures } from '../materials/light-material.js';
import { LightVariants } from '../materials/light-variants.js';
import { type LightSums, type ShadingLook, ShadingMaterial } from '../materials/shading-material.js';
import { compileMaterials } from './compile.js';
import { growTo } from './grow.js';

const clearColor = new Color();

/** Settings the lighting pass reads each frame. */
export interface LightsPassSettings extends LightBufferSettings, ShadingLook {
  readonly shadowTraceCount: number;
  readonly secondShadows: boolean;
  readonly shadowScale: number;
  readonly dithering: boolean;
}

/** One frame's input of {@link LightsPass.render}. */
export interface LightsFrame {
  readonly field: FieldTextures;
  readonly lights: Iterable<Light>;
  readonly view: ViewTransform;
  readonly settings: LightsPassSettings;
  /** Output size in pixels, and the lighting resolution relative to it (≤ 1). */
  readonly outputWidth: number;
  readonly outputHeight: number;
  readonly scale: number;
  /** Encode linear → sRGB at the end (canvas output). */
  readonly encodeSrgb: boolean;
  /** GI: runs between the light sums and the shading; returns the GI light to add (null: none). */
  readonly globalIllumination?: ((sums: LightSums) => GiLight | null) | undefined;
  /** The field's emission attachment (GI mode). */
  readonly emission?: Texture | null | undefined;
}

/**
 * Pass 2: lighting on the memoised field, in two steps.
 * - Light: each texel loops over its tile's list of lights (CPU-binned by reach), summing radiance
 *   with sdf-2d's soft-shadow trace and without it (for light penetration) into two attachments at
 *   `shadowScale` of the lighting resolution.
 * - Shading: full screen at lighting resolution; reads the field and the two sums (bilinear), so
 *   its cost does not depend on the number of lights.
 *
 * Below output resolution shading renders into a growing target and is upscaled by a blit (which
 * also encodes and dithers).
 */
export class LightsPass {
  readonly lights: LightBuffer;
  /** Σ radiance × shadow transparency (0) and Σ radiance (1), half float (or companded bytes). */
  readonly lightTarget: WebGLRenderTarget;
  readonly lowResolution: WebGLRenderTarget;
  /** Texels in use of the low-resolution target and the light target. */
  readonly used = new Vector2(1, 1);
  readonly lightUsed = new Vector2(1, 1);
  /** Resolution the shading ran at in the last frame. */
  readonly shadingSize = new Vector2(1, 1);
  /** Light programs by the frame's mix of light types. */
  private readonly programs: LightVariants;
  /** Light types the last frame's light program handled (fewer than all: a variant). */
  programTypes = 0;
  private readonly shading: ShadingMaterial;
  private readonly blit = new BlitMaterial();
  private readonly quad = new FullScreenQuad();
  private drawCount = 0;
  private readonly lightSize = new Vector2();
  private readonly lowSize = new Vector2();
  private readonly sums: { -readonly [K in keyof LightSums]: LightSums[K] };

  constructor(
    readonly types: readonly LightDescriptor[],
    /** 8-bit targets with companded values (no float render targets). */
    byteField = false,
  ) {
    const storage = byteField ? UnsignedByteType : HalfFloatType;
    this.lights = new LightBuffer(types);
    this.programs = new LightVariants(types, byteField);
    this.shading = new ShadingMaterial({ byteField, types });
    this.lightTarget = new WebGLRenderTarget(1, 1, {
      count: 2,
      depthBuffer: false,
      type: storage,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.lightTarget.textures[0]!.name = 'three-sdf2d.shadowed';
    this.lightTarget.textures[1]!.name = 'three-sdf2d.unshadowed';
    this.lowResolution = new WebGLRenderTarget(1, 1, {
      depthBuffer: false,
      type: storage,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.lowResolution.texture.name = 'three-sdf2d.lights';
    this.sums = {
      shadowed: this.lightTarget.textures[0]!,
      unshadowed: this.lightTarget.textures[1]!,
      used: this.lightUsed,
      size: this.lightSize,
      empty: true,
    };
  }

  /**
   * Compiles the light, shading and blit programs (in parallel where the browser can) and waits
   * for the light variants started by earlier frames.
   */
  compile(renderer: WebGLRenderer): Promise<unknown> {
    return Promise.all([
      compileMaterials(renderer, [this.shading, this.blit, this.programs.all], null),
      this.programs.settled(),
    ]);
  }

  /** Sets the shadow trace's defines ahead of {@link compile} (they recompile). */
  setShadowTrace(steps: number, secondShadows: boolean): void {
    this.programs.all.shadowSteps = steps;
    this.programs.all.occluderNearestLight = !secondShadows;
  }

  /** Uploads and bins the lights, sums them, shades the field into `target` (null: canvas). */
  render(renderer: WebGLRenderer, frame: LightsFrame, target: WebGLRenderTarget | null): void {
    const s = frame.settings;
    this.drawCount = 0;
    this.lights.update(frame.lights, frame.view, s);
    this.setShadowTrace(s.shadowTraceCount, s.secondShadows);
    this.programs.all.setField(frame.field);
    const light = this.programs.select(renderer, this.lightTarget, this.lights.present);
    light.shadowSteps = s.shadowTraceCount;
    light.occluderNearestLight = !s.secondShadows;
    light.setField(frame.field);
    this.programTypes = this.programs.typesIn(light);
    light.setLights(this.lights);
    this.shading.setLights(this.lights);
    this.shading.setField(frame.field);
    this.shading.setLook(s);

    const direct = frame.scale >= 0.999;
    const w = direct ? frame.outputWidth : Math.max(1, Math.round(frame.outputWidth * frame.scale));
    const h = direct ? frame.outputHeight : Math.max(1, Math.round(frame.outputHeight * frame.scale));
    const shadowScale = Math.min(1, Math.max(0.1, s.shadowScale));
    growTo(this.lightTarget, this.lightUsed, w * shadowScale, h * shadowScale);
    light.texelWorld = frame.view.size.x / this.lightUsed.x;
    this.lightSize.set(this.lightTarget.width, this.lightTarget.height);
    this.shading.setLightSums(this.sums);
    renderer.setRenderTarget(this.lightTarget);
    // No light reaches the view: both sums are zero (in either encoding), a clear is enough.
    this.sums.empty = this.lights.drawn === 0;
    if (this.sums.empty) this.clearSums(renderer);
    else this.draw(renderer, light);
    const gi = frame.globalIllumination?.(this.sums) ?? null;
    this.shading.setGlobalIllumination(gi, frame.emission ?? null);

    const eightBit = target ? target.texture.type === UnsignedByteType : true;
    const dither = s.dithering && eightBit;
    if (direct) {
      this.shading.pixelSize = frame.view.size.x / frame.outputWidth;
      this.shading.encodeSrgb = frame.encodeSrgb;
      this.shading.dither = dither;
      renderer.setRenderTarget(target);
      this.draw(renderer, this.shading);
      this.shadingSize.set(frame.outputWidth, frame.outputHeight);
      return;
    }
    growTo(this.lowResolution, this.used, w, h);
    this.shading.pixelSize = frame.view.size.x / this.used.x;
    this.shading.encodeSrgb = false;
    this.shading.dither = false;
    renderer.setRenderTarget(this.lowResolution);
    this.draw(renderer, this.shading);
    this.lowSize.set(this.lowResolution.width, this.lowResolution.height);
    this.blit.setSource(this.lowResolution.texture, this.used, this.lowSize);
    this.blit.encodeSrgb = frame.encodeSrgb;
    this.blit.dither = dither;
    renderer.setRenderTarget(target);
    this.draw(renderer, this.blit);
    this.shadingSize.copy(this.used);
  }

  private clearSums(renderer: WebGLRenderer): void {
    renderer.getClearColor(clearColor);
    const alpha = renderer.getClearAlpha();
    renderer.setClearColor(0x000000, 1);
    renderer.clear(true, false, false);
    renderer.setClearColor(clearColor, alpha);
  }

  /** Draw calls of the last frame. */
  get draws(): number {
    return this.drawCount;
  }

  private draw(renderer: WebGLRenderer, material: ShaderMaterial): void {
    this.quad.material = material;
    // The same program may draw again with new values (three re-uploads only when told).
    material.uniformsNeedUpdate = true;
    this.quad.render(renderer);
    this.drawCount++;
  }

  dispose(): void {
    this.shading.dispose();
    this.programs.dispose();
    this.blit.dispose();
    this.lightTarget.dispose();
    this.lowResolution.dispose();
    this.lights.dispose();
    this.quad.dispose();
  }
}
