/**
 * The backend seam: {@link SdfRenderer} builds its stages through a {@link PipelineBackend} and
 * talks to them only through the stage interfaces below, so a second implementation of each
 * stage (WebGPU, a later issue) is dropped in by writing another backend object, without
 * touching renderer.ts, the public API or react-sdf2d. Every stage is
 * `render(renderer, input, output)` with its options at construction; outputs are the records of
 * frame.ts, filled in place (`createOutput()` makes one per renderer build).
 *
 * @see the "Architecture" section of the package README.
 */
import type { Vector2, WebGLRenderer, WebGLRenderTarget } from 'three';
import type { ShapeDescriptor } from './drawables/descriptor.js';
import type { FieldTextures, GiLight, LightSums, Writable } from './frame.js';
import type { CascadeLayout } from './gi/layout.js';
import { type FieldInput, FieldStage, type FieldStageOptions } from './passes/field-stage.js';
import { type CascadeListener, type GiFrame, GiPass } from './passes/gi-pass.js';
import { type LightSumsInput, type LightSumsOptions, LightSumsPass } from './passes/light-sums-pass.js';
import { type ShadingInput, type ShadingOptions, ShadingPass } from './passes/shading-pass.js';

/** What every stage of the frame is: one contract, like three's `Pass`. */
export interface Stage<Input, Output, Renderer = WebGLRenderer> {
  /** Debug name (`three-sdf2d.<stage>`). */
  readonly name: string;
  /** Draw calls of the last frame. */
  readonly draws: number;
  render(renderer: Renderer, input: Input, output: Output): void;
  compile(renderer: Renderer): Promise<unknown>;
  dispose(): void;
}

/** Stage 1: shapes → the memoised field. */
export interface FieldStageApi extends Stage<FieldInput, Writable<FieldTextures>> {
  createOutput(): Writable<FieldTextures>;
  /** Queues the shader variants a shape type needs. */
  register(descriptor: ShapeDescriptor): void;
  /** Bytes of scene data the last frame uploaded. */
  readonly uploadedBytes: number;
}

/** Stage 2: lights + field → the light sums. */
export interface LightSumsStageApi extends Stage<LightSumsInput, Writable<LightSums>> {
  createOutput(): Writable<LightSums>;
  setShadowTrace(steps: number, secondShadows: boolean): void;
  /** Light types the last frame's program handled. */
  readonly programTypes: number;
  /** The last frame's binning numbers. */
  readonly lights: {
    readonly drawn: number;
    readonly culled: number;
    readonly tiling: {
      readonly leaves: number;
      readonly maxPerTile: number;
      readonly averagePerTile: number;
    };
  };
}

/** Stage 3 (GI builds): light sums + field (with emission) → the GI light. */
export interface GiStageApi extends Stage<GiFrame, Writable<GiLight>> {
  createOutput(): Writable<GiLight>;
  /** The last frame's cascade layout (null before the first). */
  readonly layout: CascadeLayout | null;
  onCascade: CascadeListener | null;
}

/** Stage 4: field + light sums (+ GI light) → the output image. */
export interface ShadingStageApi extends Stage<ShadingInput, WebGLRenderTarget | null> {
  /** Resolution the shading ran at in the last frame. */
  readonly shadingSize: Vector2;
}

/** Makes the stages of one renderer build. */
export interface PipelineBackend {
  readonly name: string;
  createField(options: FieldStageOptions): FieldStageApi;
  createLightSums(options: LightSumsOptions): LightSumsStageApi;
  createGi(): GiStageApi;
  createShading(options: ShadingOptions): ShadingStageApi;
}

/** The WebGL 2 backend (three's WebGLRenderer): the stages of passes/ and gi/. */
export const webglBackend: PipelineBackend = {
  name: 'webgl2',
  createField: (options) => new FieldStage(options),
  createLightSums: (options) => new LightSumsPass(options),
  createGi: () => new GiPass(),
  createShading: (options) => new ShadingPass(options),
};
