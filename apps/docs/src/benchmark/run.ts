import { Color, Vector2, WebGLRenderer } from 'three';
import { Circle, CircleLight, SdfRenderer } from 'three-sdf2d';

/** One measured scene. */
export interface BenchResult {
  readonly objects: number;
  readonly lights: number;
  /** Median and 90th-percentile frame time, ms (render + a 1-pixel read-back that waits for the GPU). */
  readonly medianMs: number;
  readonly p90Ms: number;
  readonly objectsPerTile: number;
  readonly maxObjectsPerTile: number;
  readonly drawCalls: number;
}

export interface BenchOptions {
  readonly width: number;
  readonly height: number;
  readonly counts: readonly number[];
  readonly lightCounts: readonly number[];
  /** Measured frames per scene (after warm-up). */
  readonly frames: number;
  readonly onResult: (result: BenchResult) => void;
  readonly onProgress: (text: string) => void;
  /** Set by the page to abandon a run (navigation, a new run). */
  readonly signal: AbortSignal;
}

const nextFrame = () => new Promise<number>((resolve) => requestAnimationFrame(resolve));

function quantile(sorted: readonly number[], q: number): number {
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? Number.NaN;
}

/** The GPU's name, when the browser tells (Firefox and Safari may not). */
export function gpuName(renderer: WebGLRenderer): string {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
}

/**
 * Measures frame time for every (lights, objects) pair: random circles of radius 4–14 over a
 * 1920-unit-wide view, lights on a circle, everything moving a little each frame so no work is
 * skipped. The canvas is the reader's; the numbers are their GPU's.
 */
export async function runBenchmark(canvasHost: HTMLElement, options: BenchOptions): Promise<string> {
  const renderer = new WebGLRenderer({ preserveDrawingBuffer: false });
  // No inline CSS size: large canvases are drawn at full resolution but shown scaled to the page.
  renderer.setSize(options.width, options.height, false);
  canvasHost.replaceChildren(renderer.domElement);
  const gl = renderer.getContext();
  const pixel = new Uint8Array(4);
  const gpu = gpuName(renderer);
  const view = new Vector2(1920, (1920 * options.height) / options.width);
  let seed = 11;
  const random = () => {
    seed = (seed * 16807) % 2147483647;
    return seed / 2147483647;
  };

  try {
    for (const lightCount of options.lightCounts) {
      for (const objects of options.counts) {
        if (options.signal.aborted) return gpu;
        options.onProgress(`${objects} objects, ${lightCount} lights: compiling…`);
        const sdf = new SdfRenderer(renderer, { settings: { backgroundColor: new Color(0.9, 0.9, 0.9) } });
        sdf.setViewArea(new Vector2(0, 0), view);
        const circles = Array.from({ length: objects }, (_, i) => {
          const c = new Circle(new Vector2(random() * view.x, random() * view.y), 4 + 10 * random(), {
            color: new Color().setHSL(i / objects, 0.6, 0.5),
          });
          return { c, phase: random() * 6.28 };
        });
        sdf.add(...circles.map((o) => o.c));
        const lights = Array.from({ length: lightCount }, (_, i) => {
          const a = (i / lightCount) * Math.PI * 2;
          return new CircleLight(
            new Vector2(view.x * (0.5 + 0.35 * Math.cos(a)), view.y * (0.5 + 0.35 * Math.sin(a))),
            new Color().setHSL(i / lightCount, 0.8, 0.6),
            300,
          );
        });
        sdf.add(...lights);
        await sdf.compile();

        const times: number[] = [];
        for (let f = 0; f < options.frames + 3; f++) {
          await nextFrame();
          if (options.signal.aborted) break;
          const t0 = performance.now();
          for (const o of circles) o.c.center.x += Math.sin(f + o.phase) * 0.5;
          sdf.render();
          // readPixels blocks until the GPU has finished the frame: this times the whole pipeline.
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
          if (f >= 3) times.push(performance.now() - t0); // the first frames warm caches up
        }
        const sorted = [...times].sort((a, b) => a - b);
        const stats = sdf.stats;
        options.onResult({
          objects,
          lights: lightCount,
          medianMs: quantile(sorted, 0.5),
          p90Ms: quantile(sorted, 0.9),
          objectsPerTile: stats.averageObjectsPerTile,
          maxObjectsPerTile: stats.maxObjectsPerTile,
          drawCalls: stats.drawCalls,
        });
        sdf.dispose();
      }
    }
  } finally {
    renderer.dispose();
  }
  return gpu;
}
