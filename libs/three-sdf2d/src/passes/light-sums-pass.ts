import {
  HalfFloatType,
  LinearFilter,
  UnsignedByteType,
  Vector2,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import type { ViewTransform } from '../coordinates.js';
import type { FieldTextures, LightSums, Writable } from '../frame.js';
import type { Light, LightDescriptor } from '../lights/descriptor.js';
import { LightBuffer, type LightBufferSettings } from '../lights/light-buffer.js';
import { compileMaterials } from '../materials/compile.js';
import { LightVariants } from '../materials/light-variants.js';
import { FullScreenPass } from './full-screen-pass.js';
import { growTo } from './grow.js';

/** Options of {@link LightSumsPass}. */
export interface LightSumsOptions {
  /** Light types, in the order of their type index in the light data. */
  readonly types: readonly LightDescriptor[];
  /** 8-bit targets with companded values (no float render targets). @defaultValue false */
  readonly byteField?: boolean;
}

/** Settings the light sums read each frame. */
export interface LightSumsSettings extends LightBufferSettings {
  readonly shadowTraceCount: number;
  readonly secondShadows: boolean;
  readonly shadowScale: number;
}

/** One frame's input of {@link LightSumsPass.render}. */
export interface LightSumsInput {
  readonly field: FieldTextures;
  readonly lights: Iterable<Light>;
  readonly view: ViewTransform;
  readonly settings: LightSumsSettings;
  /** Lighting resolution in pixels (the sums run at `shadowScale` of it). */
  readonly width: number;
  readonly height: number;
}

/**
 * Stage 2, the light sums: uploads and bins the lights by reach, then each texel loops over its
 * tile's lights, summing radiance with sdf-2d's soft-shadow trace and without it (for light
 * penetration) into two attachments at `shadowScale` of the lighting resolution. Its output is
 * the {@link LightSums} record GI and the shading read.
 */
export class LightSumsPass extends FullScreenPass {
  readonly lights: LightBuffer;
  /** Σ radiance × shadow transparency (0) and Σ radiance (1), half float (or companded bytes). */
  readonly target: WebGLRenderTarget;
  /** Light types the last frame's light program handled (fewer than all: a variant). */
  programTypes = 0;
  private readonly programs: LightVariants;

  constructor(options: LightSumsOptions) {
    super('three-sdf2d.lightSums');
    const byteField = options.byteField ?? false;
    this.lights = new LightBuffer(options.types);
    this.programs = new LightVariants(options.types, byteField);
    this.target = new WebGLRenderTarget(1, 1, {
      count: 2,
      depthBuffer: false,
      type: byteField ? UnsignedByteType : HalfFloatType,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
    });
    this.target.textures[0]!.name = 'three-sdf2d.shadowed';
    this.target.textures[1]!.name = 'three-sdf2d.unshadowed';
  }

  /** A record for {@link render}'s output, pointing at this stage's target. */
  createOutput(): Writable<LightSums> {
    return {
      shadowed: this.target.textures[0]!,
      unshadowed: this.target.textures[1]!,
      used: new Vector2(1, 1),
      size: new Vector2(1, 1),
      empty: true,
      table: this.lights,
    };
  }

  /** Compiles the all-types light program and waits for variants started by earlier frames. */
  compile(renderer: WebGLRenderer): Promise<unknown> {
    return Promise.all([compileMaterials(renderer, [this.programs.all], null), this.programs.settled()]);
  }

  /** Sets the shadow trace's defines ahead of {@link compile} (they recompile). */
  setShadowTrace(steps: number, secondShadows: boolean): void {
    this.programs.all.shadowSteps = steps;
    this.programs.all.occluderNearestLight = !secondShadows;
  }

  /** Bins the lights and draws the sums; `output` receives them. */
  render(renderer: WebGLRenderer, input: LightSumsInput, output: Writable<LightSums>): void {
    const s = input.settings;
    this.begin();
    this.lights.update(input.lights, input.view, s);
    this.setShadowTrace(s.shadowTraceCount, s.secondShadows);
    this.programs.all.setField(input.field);
    const light = this.programs.select(renderer, this.target, this.lights.present);
    light.shadowSteps = s.shadowTraceCount;
    light.occluderNearestLight = !s.secondShadows;
    light.setField(input.field);
    this.programTypes = this.programs.typesIn(light);
    light.setLights(this.lights);
    const shadowScale = Math.min(1, Math.max(0.1, s.shadowScale));
    growTo(this.target, output.used as Vector2, input.width * shadowScale, input.height * shadowScale);
    (output.size as Vector2).set(this.target.width, this.target.height);
    light.texelWorld = input.view.size.x / output.used.x;
    renderer.setRenderTarget(this.target);
    // No light reaches the view: both sums are zero (in either encoding), a clear is enough.
    output.empty = this.lights.drawn === 0;
    if (output.empty) this.clear(renderer);
    else this.draw(renderer, light);
  }

  override dispose(): void {
    super.dispose();
    this.programs.dispose();
    this.target.dispose();
    this.lights.dispose();
  }
}
