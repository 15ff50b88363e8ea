// The thesis-scene benchmark's page driver: the seeded scene, setup, interleaved timing, coverage
// and captures on e2e/pages/sdf-bench. render.ts orchestrates; this file talks to the page.
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { median } from './median.ts';
import { height, num, width } from './render-flags.ts';
import { type Sdf2dConfig, stepsUpTo } from './sdf2d-configs.ts';

export type Variant = 'naive' | 'memoised' | 'tiled' | 'tiledAlt' | 'sdf2d';

/** What e2e/pages/sdf-bench exposes on window. */
interface BenchApi {
  setup(variant: Variant, scene: object, sdf2d: Sdf2dConfig): Promise<boolean>;
  use(variant: Variant): void;
  run(frames: number): number[];
  coverage(scene: object): { coverage: number; extra: number };
  capture(): string;
  teardown(variant?: Variant): void;
  stats(): Record<string, number>;
}
export type W = { bench: BenchApi; __ready?: boolean };

/** The thesis scene: random circles and coloured circle lights, seeded. */
export function makeScene(objects: number, lights: number, coverage = false) {
  let s = num('seed') * 7919;
  const rnd = () => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647;
  };
  const unit = height / 1080;
  const circles = Array.from({ length: objects }, () => [
    rnd() * width,
    rnd() * height,
    (10 + rnd() * 40) * unit,
  ]);
  const palette = [
    [1, 0.8, 0.6],
    [0.6, 0.75, 1],
    [1, 0.6, 0.9],
    [0.7, 1, 0.7],
  ];
  const lightList = Array.from({ length: lights }, (_, i) => {
    const a = (i / Math.max(1, lights)) * Math.PI * 2 + 0.5;
    const c = palette[i % palette.length]!;
    return [
      width * (0.5 + 0.3 * Math.cos(a)),
      height * (0.5 + 0.3 * Math.sin(a)),
      c[0],
      c[1],
      c[2],
      0.3 / Math.sqrt(lights / 2),
    ];
  });
  return {
    width,
    height,
    circles,
    // Coverage is geometric: no lights, ambient 1, no penetration loss, so a pixel shows as object
    // (red over blue) exactly when the renderer's coverage of it exceeds one half.
    lights: coverage ? [] : lightList,
    shadowTraceCount: num('steps'),
    distanceScale: num('distance-scale'),
    coverage,
  };
}

/** Largest step of the reference sdf-2d configuration (8×8 tiles), checked to drop nothing below. */
export const REFERENCE_CAP = 64;
/** sdf-2d's configuration for every later setup (the fastest complete one once measured). */
export const sdf2dChoice: { config: Sdf2dConfig } = {
  config: { tileMultiplier: 8, circleSteps: stepsUpTo(64) },
};
export const setup = (page: Page, variant: Variant, scene: object, sdf2d = sdf2dChoice.config) =>
  page.evaluate(([v, sc, c]) => (window as unknown as W).bench.setup(v, sc, c), [
    variant,
    scene,
    sdf2d,
  ] as const);
export const runFrames = (page: Page, variant: Variant, n: number): Promise<number[]> =>
  page.evaluate(
    ([v, k]) => {
      const b = (window as unknown as W).bench;
      b.use(v);
      return b.run(k);
    },
    [variant, n] as const,
  );

/**
 * Times several variants on the same scene, interleaving their frames round by round so a changing
 * machine load (SwiftShader shares the CPU) hits every variant alike. Returns median ms per variant.
 */
export async function timeInterleaved(
  page: Page,
  variants: Variant[],
  scene: object,
  frames: number,
  warmup: number,
) {
  for (const v of variants) await setup(page, v, scene);
  for (const v of variants) await runFrames(page, v, warmup);
  const times = new Map<Variant, number[]>(variants.map((v) => [v, []]));
  for (let i = 0; i < frames; i++)
    for (const v of variants) times.get(v)!.push(...(await runFrames(page, v, 1)));
  const out = new Map<Variant, { ms: number; times: number[]; stats: object }>();
  for (const v of variants) {
    await page.evaluate((x) => (window as unknown as W).bench.use(x), v);
    const stats = await page.evaluate(() => (window as unknown as W).bench.stats());
    out.set(v, { ms: median(times.get(v)!), times: times.get(v)!, stats });
  }
  await page.evaluate(() => (window as unknown as W).bench.teardown());
  return out;
}

export async function coverageOf(
  page: Page,
  variant: Variant,
  objects: number,
  lights: number,
  sdf2d = sdf2dChoice.config,
) {
  const scene = makeScene(objects, lights, true);
  await setup(page, variant, scene, sdf2d);
  const result = (await page.evaluate((sc) => (window as unknown as W).bench.coverage(sc), scene)) as {
    coverage: number;
    extra: number;
  };
  await page.evaluate(() => (window as unknown as W).bench.teardown());
  return result;
}

export async function capture(page: Page, variant: Variant): Promise<PNG> {
  await setup(page, variant, makeScene(num('objects'), num('lights')));
  const url: string = await page.evaluate(() => (window as unknown as W).bench.capture());
  await page.evaluate(() => (window as unknown as W).bench.teardown());
  return PNG.sync.read(Buffer.from(url.split(',')[1]!, 'base64'));
}

export function sideBySide(a: PNG, b: PNG): Buffer {
  const out = new PNG({ width: a.width + b.width, height: Math.max(a.height, b.height) });
  PNG.bitblt(a, out, 0, 0, a.width, a.height, 0, 0);
  PNG.bitblt(b, out, 0, 0, b.width, b.height, a.width, 0);
  return PNG.sync.write(out);
}
