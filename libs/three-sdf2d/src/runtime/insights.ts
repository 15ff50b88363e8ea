import type { SdfRenderer } from '../renderer.js';
import { GpuTimer } from './gpu-timer.js';

/** One pass of the frame. */
export interface PassInsights {
  /** Resolution scale from the settings (`distanceScale` / `lightsScale`). */
  readonly scale: number;
  /** Pixels actually rendered. */
  readonly width: number;
  readonly height: number;
  /** Smoothed GPU time (EXT_disjoint_timer_query_webgl2), or null where it is unavailable. */
  readonly gpuMs: number | null;
}

/** What {@link RendererInsights.get} reports. */
export interface SdfInsights {
  readonly webglVersion: 1 | 2;
  /** Unmasked vendor / renderer strings when WEBGL_debug_renderer_info is exposed. */
  readonly vendor: string;
  readonly renderer: string;
  readonly extensions: readonly string[];
  /** Shader programs alive in the three.js renderer. */
  readonly programs: number;
  /** Frames per second over the last second of `render()` calls. */
  readonly fps: number;
  readonly drawCalls: number;
  /** CPU time of the last `render()`, ms. */
  readonly cpuMs: number;
  readonly gpuTimerAvailable: boolean;
  readonly distance: PassInsights & {
    readonly shapes: number;
    readonly tiles: number;
    readonly tilesDrawn: number;
    readonly averageObjectsPerTile: number;
    readonly maxObjectsPerTile: number;
  };
  /**
   * The light pass; in GI mode its GPU time covers the light sums only (the cascades and the
   * shading after them are in `gi`).
   */
  readonly lights: PassInsights & { readonly lights: number; readonly lightsCulled: number };
  /** GI mode's cascades, or null when GI did not run in the last frame. */
  readonly gi: {
    readonly cascades: number;
    readonly probesX: number;
    readonly probesY: number;
    /** Smoothed GPU ms per cascade, index = cascade (0 = finest), null where unavailable. */
    readonly cascadeGpuMs: readonly (number | null)[];
    /** Gather + shading after the cascades. */
    readonly shadingGpuMs: number | null;
  } | null;
}

const DISTANCE = 0;
const LIGHTS = 1;
/** Gather + shading after the cascades (GI mode). */
const GI_SHADING = 2;
/** Section of cascade i is GI_CASCADE + i. */
const GI_CASCADE = 3;
const MAX_CASCADES = 12;

/**
 * Collects the numbers behind sdf-2d's `insights` for an {@link SdfRenderer}: static facts about
 * the context, and per-pass resolution, object counts and GPU time of the frames it renders.
 *
 * @example
 * ```ts
 * const insights = new RendererInsights(sdf);
 * setInterval(() => console.table(insights.get()?.distance), 1000);
 * ```
 */
export class RendererInsights {
  private timer: GpuTimer;
  private readonly frameTimes: number[] = [];
  private readonly info: { webglVersion: 1 | 2; vendor: string; renderer: string };

  constructor(
    readonly sdf: SdfRenderer,
    private readonly now: () => number = () => performance.now(),
  ) {
    const gl = sdf.renderer.getContext();
    this.timer = new GpuTimer(gl as WebGL2RenderingContext, GI_CASCADE + MAX_CASCADES);
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    this.info = {
      webglVersion:
        typeof WebGL2RenderingContext !== 'undefined' && gl instanceof WebGL2RenderingContext ? 2 : 1,
      vendor: String(gl.getParameter(debug ? debug.UNMASKED_VENDOR_WEBGL : gl.VENDOR) ?? ''),
      renderer: String(gl.getParameter(debug ? debug.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? ''),
    };
    sdf.addEventListener('beforerender', this.onBefore);
    sdf.addEventListener('afterdistance', this.onAfterDistance);
    sdf.addEventListener('render', this.onRender);
    sdf.addEventListener('gicascade', this.onCascade);
    sdf.renderer.domElement.addEventListener('webglcontextrestored', this.onRestored);
  }

  /** The current insights, or null while the WebGL context is lost (as in sdf-2d). */
  get(): SdfInsights | null {
    const r = this.sdf.renderer;
    const gl = r.getContext();
    if (gl.isContextLost()) return null;
    const s = this.sdf.stats;
    const settings = this.sdf.settings;
    return {
      ...this.info,
      extensions: gl.getSupportedExtensions() ?? [],
      programs: r.info.programs?.length ?? 0,
      fps: this.fps(),
      drawCalls: s.drawCalls,
      cpuMs: s.cpuMs,
      gpuTimerAvailable: this.timer.available,
      distance: {
        scale: settings.distanceScale,
        width: s.distanceWidth,
        height: s.distanceHeight,
        gpuMs: this.timer.milliseconds(DISTANCE),
        shapes: s.shapes,
        tiles: s.tiles,
        tilesDrawn: s.tilesDrawn,
        averageObjectsPerTile: s.averageObjectsPerTile,
        maxObjectsPerTile: s.maxObjectsPerTile,
      },
      lights: {
        scale: settings.lightsScale,
        width: s.lightsWidth,
        height: s.lightsHeight,
        gpuMs: this.timer.milliseconds(LIGHTS),
        lights: s.lightsDrawn,
        lightsCulled: s.lightsCulled,
      },
      gi:
        s.giCascades > 0
          ? {
              cascades: s.giCascades,
              probesX: s.giProbesX,
              probesY: s.giProbesY,
              cascadeGpuMs: Array.from({ length: s.giCascades }, (_, i) =>
                this.timer.milliseconds(GI_CASCADE + i),
              ),
              shadingGpuMs: this.timer.milliseconds(GI_SHADING),
            }
          : null,
    };
  }

  dispose(): void {
    this.sdf.removeEventListener('beforerender', this.onBefore);
    this.sdf.removeEventListener('afterdistance', this.onAfterDistance);
    this.sdf.removeEventListener('render', this.onRender);
    this.sdf.removeEventListener('gicascade', this.onCascade);
    this.sdf.renderer.domElement.removeEventListener('webglcontextrestored', this.onRestored);
    this.timer.dispose();
  }

  private fps(): number {
    const t = this.frameTimes;
    const first = t[0];
    const last = t[t.length - 1];
    if (t.length < 2 || first === undefined || last === undefined || last <= first) return 0;
    return ((t.length - 1) * 1000) / (last - first);
  }

  private readonly onBefore = (): void => {
    this.timer.poll();
    this.timer.begin(DISTANCE);
  };

  private readonly onAfterDistance = (): void => this.timer.begin(LIGHTS);

  private readonly onCascade = (e: { cascade: number; phase: 'begin' | 'end' }): void => {
    if (e.cascade >= MAX_CASCADES) return;
    if (e.phase === 'begin') this.timer.begin(GI_CASCADE + e.cascade);
    else if (e.cascade === 0) this.timer.begin(GI_SHADING);
  };

  private readonly onRender = (): void => {
    this.timer.end();
    const now = this.now();
    this.frameTimes.push(now);
    while (this.frameTimes.length > 2 && (this.frameTimes[0] ?? now) < now - 1000) this.frameTimes.shift();
  };

  private readonly onRestored = (): void => {
    // Queries of the lost context are gone; start over on the new one.
    this.timer = new GpuTimer(
      this.sdf.renderer.getContext() as WebGL2RenderingContext,
      GI_CASCADE + MAX_CASCADES,
    );
  };
}
