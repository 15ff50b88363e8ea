import type { WebGLRenderer } from 'three';
import { describe, it } from 'vitest';
import { builtinLightTypes } from '../../src/lights/builtin.js';
import { LightBuffer } from '../../src/lights/light-buffer.js';
import { DistancePass } from '../../src/passes/distance-pass.js';
import { DistancePlanner } from '../../src/passes/distance-plan.js';
import { FieldTarget } from '../../src/passes/field-target.js';
import { defaultSettings } from '../../src/settings.js';
import { benchScene } from './scenes.js';

/**
 * The main thread's share of a frame in Node, on e2e/bench/pipeline.ts's two scenes at 1920×1080
 * (field at distanceScale 0.5): tile planning, writing the tiles (distance pass, GL calls faked)
 * and light binning, each for a static frame and for one where one shape / light moves.
 * A measurement, not a check, so it runs only when asked:
 * `SDF_BENCH=1 pnpm vitest run libs/three-sdf2d/test/bench/main-thread.test.ts` prints median ms.
 */
const renderer = {
  initTexture: () => undefined,
  getContext: () => ({ TEXTURE_2D: 1, texSubImage2D: () => undefined, pixelStorei: () => undefined }),
  properties: { get: () => ({ __webglTexture: {} }) },
  state: { bindTexture: () => undefined },
  render: () => undefined,
  setRenderTarget: () => undefined,
  clear: () => undefined,
} as unknown as WebGLRenderer;

/** Median ms of `run` over `frames` calls, after `warm` unmeasured ones (the JIT settles). */
function median(run: () => void, frames = 30, warm = 15): number {
  for (let i = 0; i < warm; i++) run();
  const times: number[] = [];
  for (let i = 0; i < frames; i++) {
    const t = performance.now();
    run();
    times.push(performance.now() - t);
  }
  times.sort((a, b) => a - b);
  return times[frames >> 1]!;
}

const enabled =
  (globalThis as { process?: { env: Record<string, string | undefined> } }).process?.env.SDF_BENCH === '1';

for (const [objects, lights] of [
  [1000, 1024],
  [10000, 4096],
] as const) {
  describe.runIf(enabled)(`main thread, ${objects} objects + ${lights} lights`, () => {
    const s = benchScene(objects, lights);
    const settings = defaultSettings();
    const pass = new DistancePass(1024);
    const planner = new DistancePlanner(pass.programs);
    const field = new FieldTarget(false, false);
    field.resize(960, 540);
    const buffer = new LightBuffer(builtinLightTypes);
    const frame = () => {
      pass.render(renderer, planner.plan(s.shapes, s.view, settings, field.used.x), field);
      // In the browser the variants compile after the first frames; here they are ready at once.
      for (const v of pass.programs.variants.values()) v.ready = true;
    };
    let step = 0;
    const wiggle = <T extends { center: { x: number } }>(list: readonly T[]) => {
      const item = list[(step * 7919) % list.length]!;
      item.center.x += step++ % 2 === 0 ? 0.5 : -0.5;
    };
    it('prints median ms per frame', () => {
      const ms = {
        fieldStatic: median(frame),
        fieldOneShapeMoves: median(
          () => {
            wiggle(s.shapes);
            frame();
          },
          10,
          3,
        ),
        lightsStatic: median(() => buffer.update(s.lights, s.view, settings)),
        lightsOneLightMoves: median(() => {
          wiggle(s.lights);
          buffer.update(s.lights, s.view, settings);
        }),
      };
      console.log(
        `${objects} objects + ${lights} lights, ms:`,
        JSON.stringify(ms, (_, v) => (typeof v === 'number' ? Number(v.toFixed(2)) : v)),
      );
    });
  });
}
