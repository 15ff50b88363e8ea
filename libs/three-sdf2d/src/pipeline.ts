import type { Vector2 } from 'three';
import type {
  FieldStageApi,
  GiStageApi,
  LightSumsStageApi,
  PipelineBackend,
  ShadingStageApi,
} from './backend.js';
import type { ViewTransform } from './coordinates.js';
import type { ShapeDescriptor } from './drawables/descriptor.js';
import type { Shape } from './drawables/shape.js';
import type { FieldTextures, GiLight, LightSums, Writable } from './frame.js';
import type { Light, LightDescriptor } from './lights/descriptor.js';
import type { FieldInput } from './passes/field-stage.js';
import type { CascadeListener, GiFrame } from './passes/gi-pass.js';
import type { LightSumsInput } from './passes/light-sums-pass.js';
import type { ShadingInput } from './passes/shading-pass.js';
import type { SdfFrameStats, SdfSettings } from './settings.js';

/** The stages of one renderer build and the output records they pass on (made once per build). */
export interface Pipeline {
  readonly field: FieldStageApi;
  readonly lightSums: LightSumsStageApi;
  /** GI builds only. */
  readonly gi: GiStageApi | null;
  readonly shading: ShadingStageApi;
  readonly fieldOut: Writable<FieldTextures>;
  readonly sumsOut: Writable<LightSums>;
  readonly giOut: Writable<GiLight> | null;
}

/** What a build needs to know. */
export interface PipelineOptions {
  readonly maxUniforms: number;
  readonly byteField: boolean;
  /** Build for GI: the field gets an emission attachment and a GI stage exists. */
  readonly gi: boolean;
  readonly paletteSize: number;
  readonly shapeTypes: readonly ShapeDescriptor[];
  readonly lightTypes: readonly LightDescriptor[];
  readonly settings: SdfSettings;
  readonly onCompiled: () => void;
  readonly onCascade: CascadeListener;
}

/** Makes every stage of one build through `backend` (the seam a second backend plugs into). */
export function buildPipeline(backend: PipelineBackend, o: PipelineOptions): Pipeline {
  const field = backend.createField({
    maxUniforms: o.maxUniforms,
    byteField: o.byteField,
    emission: o.gi,
    paletteSize: o.paletteSize,
    types: o.shapeTypes,
    onCompiled: o.onCompiled,
  });
  const lightSums = backend.createLightSums({ types: o.lightTypes, byteField: o.byteField });
  lightSums.setShadowTrace(o.settings.shadowTraceCount, o.settings.secondShadows);
  const gi = o.gi ? backend.createGi() : null;
  if (gi) gi.onCascade = o.onCascade;
  const shading = backend.createShading({ types: o.lightTypes, byteField: o.byteField });
  return {
    field,
    lightSums,
    gi,
    shading,
    fieldOut: field.createOutput(),
    sumsOut: lightSums.createOutput(),
    giOut: gi?.createOutput() ?? null,
  };
}

/** Each stage's input record, made once and refilled every frame (no per-frame allocation). */
export class StageInputs {
  readonly field: Writable<FieldInput>;
  readonly sums: Writable<LightSumsInput>;
  readonly gi: Writable<GiFrame>;
  readonly shading: Writable<ShadingInput>;

  constructor(
    shapes: Iterable<Shape>,
    lights: Iterable<Light>,
    view: ViewTransform,
    settings: SdfSettings,
    stats: SdfFrameStats,
    p: Pipeline,
  ) {
    const origin: Vector2 = view.bottomLeft;
    this.field = { shapes, view, settings, width: 1, height: 1, emitters: null, stats };
    this.sums = { field: p.fieldOut, lights, view, settings, width: 1, height: 1 };
    this.gi = { field: p.fieldOut, lightSums: p.sumsOut, outputWidth: 1, viewOrigin: origin, settings };
    this.shading = {
      field: p.fieldOut,
      lightSums: p.sumsOut,
      gi: null,
      settings,
      viewWidth: 1,
      outputWidth: 1,
      outputHeight: 1,
      scale: 1,
      encodeSrgb: false,
    };
  }
}

/** Copies the stages' numbers of the last frame into `stats`. */
export function reportStages(p: Pipeline, stats: SdfFrameStats): void {
  const lit = p.lightSums.lights;
  stats.lightsDrawn = lit.drawn;
  stats.lightsCulled = lit.culled;
  stats.lightTiles = lit.tiling.leaves;
  stats.maxLightsPerTile = lit.tiling.maxPerTile;
  stats.averageLightsPerTile = lit.tiling.averagePerTile;
  stats.lightProgramTypes = p.lightSums.programTypes;
  stats.lightsWidth = p.shading.shadingSize.x;
  stats.lightsHeight = p.shading.shadingSize.y;
  stats.uploadedBytes = p.field.uploadedBytes;
  stats.drawCalls = p.field.draws + p.lightSums.draws + (p.gi?.draws ?? 0) + p.shading.draws;
}
