// GI benchmarks, run by render.ts: (a) the dense scene at 1920×1080 with 8 lights, GI on against
// the direct path; (b) GI with 1000 emissive circles against 10; (c) per-cascade times. Frames of
// compared cases are interleaved so a changing machine load hits both alike.
import type { Browser, Page } from '@playwright/test';
import { cpuMs, findGpuProcess } from './gpu-cpu.ts';
import { median } from './median.ts';

/** The part of e2e/pages/gi-bench's window API used here. */
interface GiBenchApi {
  setup(key: string, c: object): Promise<boolean>;
  run(key: string, frames: number): number[];
  profile(key: string): {
    readBackMs: number[];
    gpuMs: (number | null)[];
    shadingGpuMs: number | null;
    distanceGpuMs: number | null;
    lightsGpuMs: number | null;
  };
  info(key: string): { stats: Record<string, number>; timerQueries: boolean };
  capture(key: string): string;
  teardown(key?: string): void;
}
type W = { giBench: GiBenchApi };

export interface GiBenchOptions {
  width: number;
  height: number;
  frames: number;
  seed: number;
  /** Where to write the screenshots. */
  capture?: (name: string, png: Buffer) => void;
  /** Settings merged into a second GI case timed in the same rounds as (a) (null: none). */
  alt?: object | null;
  /** Parts to run: 'a' (GI against direct, with per-pass times), 'b' (1000 emitters against 10). */
  parts?: readonly string[];
}

/** The dense scene of bench/lights.ts (b): 2000 seeded circles; `emitters` of them glow; `lights` ranged lights. */
function denseCase(o: GiBenchOptions, emitters: number, lights: number, gi: boolean, extra: object = {}) {
  let s = o.seed * 7919 + 2000 * 31;
  const rnd = () => {
    s = (s * 16807) % 2147483647;
    return s / 2147483647;
  };
  const unit = o.height / 1080;
  const circles = Array.from({ length: 2000 }, () => [
    rnd() * o.width,
    rnd() * o.height,
    (6 + rnd() * 24) * unit,
  ]);
  // Spread the emitters over the list (and so over the view).
  const step = 2000 / Math.max(1, emitters);
  const emitting = Array.from({ length: emitters }, (_, i) => Math.floor(i * step));
  const lightList = Array.from({ length: lights }, (_, i) => {
    const a = (i / Math.max(1, lights)) * Math.PI * 2 + 0.5;
    return [o.width * (0.5 + 0.3 * Math.cos(a)), o.height * (0.5 + 0.3 * Math.sin(a)), 1, 0.9, 0.8, 30, 80];
  });
  return {
    width: o.width,
    height: o.height,
    circles,
    emitters: emitting,
    emission: 2,
    lights: lightList,
    settings: { globalIllumination: gi, distanceScale: 1, giBounce: 0.5, ...extra },
  };
}

/** Per case: median wall ms per frame, median GPU-process CPU ms per frame (null: not measurable). */
interface Timed {
  ms: number;
  times: number[];
  cpuMs: number | null;
  cpuTimes: number[];
  stats: Record<string, number>;
}

async function interleaved(page: Page, cases: Record<string, object>, frames: number) {
  for (const [key, c] of Object.entries(cases))
    await page.evaluate(([k, x]) => (window as unknown as W).giBench.setup(k, x), [key, c] as const);
  const run = (k: string, n: number) =>
    page.evaluate(([key, count]) => (window as unknown as W).giBench.run(key, count), [k, n] as const);
  for (const key of Object.keys(cases)) await run(key, 1);
  const gpu = findGpuProcess();
  const times = new Map(Object.keys(cases).map((k) => [k, [] as number[]]));
  const cpu = new Map(Object.keys(cases).map((k) => [k, [] as number[]]));
  // Alternate the order every round so a drifting load favours no case.
  for (let i = 0; i < frames; i++)
    for (const key of i % 2 ? Object.keys(cases).reverse() : Object.keys(cases)) {
      const before = cpuMs(gpu);
      times.get(key)!.push(...(await run(key, 1)));
      const after = cpuMs(gpu);
      if (before !== null && after !== null) cpu.get(key)!.push(after - before);
    }
  const out: Record<string, Timed> = {};
  for (const key of Object.keys(cases)) {
    const { stats } = await page.evaluate((k) => (window as unknown as W).giBench.info(k), key);
    const cpuTimes = cpu.get(key)!;
    const cpuMedian = cpuTimes.length === frames ? median(cpuTimes) : null;
    out[key] = { ms: median(times.get(key)!), times: times.get(key)!, cpuMs: cpuMedian, cpuTimes, stats };
  }
  return out;
}

const ratio = (a: number | null, b: number | null) => (a !== null && b !== null && b > 0 ? a / b : null);

type Profile = Awaited<ReturnType<GiBenchApi['profile']>>;

/** Per-pass times of case `key`: medians over three profiled frames. */
async function passTimes(page: Page, key: string) {
  const runs: Profile[] = [];
  for (let i = 0; i < 3; i++)
    runs.push(await page.evaluate((k) => (window as unknown as W).giBench.profile(k), key));
  const med = (pick: (r: Profile) => number | null | undefined) => {
    const xs = runs.map(pick).filter((x): x is number => typeof x === 'number');
    return xs.length > 0 ? median(xs) : null;
  };
  const cascades = runs[0]!.gpuMs.length;
  return {
    cascadeMs: runs[0]!.readBackMs.map((_, i) => median(runs.map((r) => r.readBackMs[i]!))),
    cascadeGpuMs: Array.from({ length: cascades }, (_, i) => med((r) => r.gpuMs[i])),
    // GI: the gather and the shading; direct: null (its shading is timed with the light sums).
    shadingGpuMs: med((r) => r.shadingGpuMs),
    distanceGpuMs: med((r) => r.distanceGpuMs),
    // GI: the light sums alone; direct: the light sums and the shading.
    lightsGpuMs: med((r) => r.lightsGpuMs),
  };
}

const fmt = (x: number | null | undefined, digits = 1) => (typeof x === 'number' ? x.toFixed(digits) : 'n/a');

/** Part (a): the dense scene, GI against the direct path (and the `alt` GI case), per-pass times. */
async function partA(page: Page, o: GiBenchOptions) {
  const cases: Record<string, object> = { direct: denseCase(o, 10, 8, false), gi: denseCase(o, 10, 8, true) };
  if (o.alt) cases['alt'] = denseCase(o, 10, 8, true, o.alt);
  const a = await interleaved(page, cases, o.frames);
  if (o.capture) {
    for (const key of Object.keys(cases)) {
      const url = await page.evaluate((k) => (window as unknown as W).giBench.capture(k), key);
      o.capture(`gi-${key}`, Buffer.from(url.split(',')[1]!, 'base64'));
    }
  }
  const passes = { direct: await passTimes(page, 'direct'), gi: await passTimes(page, 'gi') };
  const { timerQueries } = await page.evaluate(() => (window as unknown as W).giBench.info('gi'));
  const [direct, gi, alt] = [a['direct']!, a['gi']!, a['alt']];
  const result = {
    cascades: gi.stats['giCascades'] ?? 0,
    probes: [gi.stats['giProbesX'] ?? 0, gi.stats['giProbesY'] ?? 0],
    probeSpacing: gi.stats['giProbesX'] ? o.width / gi.stats['giProbesX'] : 0,
    // Wall ms per frame (median of interleaved frames) and the GPU process's CPU ms per frame.
    directMs: direct.ms,
    giMs: gi.ms,
    giOverDirect: gi.ms / direct.ms,
    directCpuMs: direct.cpuMs,
    giCpuMs: gi.cpuMs,
    giOverDirectCpu: ratio(gi.cpuMs, direct.cpuMs),
    alt: alt
      ? {
          settings: o.alt,
          ms: alt.ms,
          cpuMs: alt.cpuMs,
          overDirect: alt.ms / direct.ms,
          overDirectCpu: ratio(alt.cpuMs, direct.cpuMs),
          overGi: alt.ms / gi.ms,
          overGiCpu: ratio(alt.cpuMs, gi.cpuMs),
        }
      : null,
    framesA: Object.fromEntries(Object.entries(a).map(([k, t]) => [k, t.times])),
    cpuFramesA: Object.fromEntries(Object.entries(a).map(([k, t]) => [k, t.cpuTimes])),
    // Index = cascade (0 finest): read-back synchronised, and RendererInsights' timer queries.
    cascadeMs: passes.gi.cascadeMs,
    cascadeGpuMs: passes.gi.cascadeGpuMs,
    shadingAfterGiGpuMs: passes.gi.shadingGpuMs,
    distanceGpuMs: passes.gi.distanceGpuMs,
    lightSumsGpuMs: passes.gi.lightsGpuMs,
    directDistanceGpuMs: passes.direct.distanceGpuMs,
    directLightsAndShadingGpuMs: passes.direct.lightsGpuMs,
    timerQueriesAvailable: timerQueries,
  };
  console.log(
    `\n| GI benchmark (${o.width}×${o.height}, dense scene) | wall ms | ratio | GPU-process CPU ms | ratio | goal |`,
  );
  console.log('| --- | ---: | ---: | ---: | ---: | ---: |');
  console.log(`| direct path, 8 lights | ${fmt(direct.ms)} | | ${fmt(direct.cpuMs)} | | |`);
  console.log(
    `| GI (${result.cascades} cascades, ${result.probes.join('×')} probes), 8 lights + 10 emitters | ${fmt(gi.ms)} | ${fmt(result.giOverDirect, 2)}× | ${fmt(gi.cpuMs)} | ${fmt(result.giOverDirectCpu, 2)}× | ≤ 2× |`,
  );
  if (alt && result.alt)
    console.log(
      `| GI with ${JSON.stringify(o.alt)} | ${fmt(alt.ms)} | ${fmt(result.alt.overDirect, 2)}× | ${fmt(alt.cpuMs)} | ${fmt(result.alt.overDirectCpu, 2)}× | |`,
    );
  const d = passes.direct;
  const g = passes.gi;
  console.log('\n| pass | direct GPU ms | GI GPU ms | GI ms (read-back synchronised) |');
  console.log('| --- | ---: | ---: | ---: |');
  console.log(`| distance (GI: with emission) | ${fmt(d.distanceGpuMs)} | ${fmt(g.distanceGpuMs)} | |`);
  console.log(`| light sums (direct: + shading) | ${fmt(d.lightsGpuMs)} | ${fmt(g.lightsGpuMs)} | |`);
  for (const [i, ms] of g.cascadeMs.entries())
    console.log(`| cascade ${i} | | ${fmt(g.cascadeGpuMs[i])} | ${ms.toFixed(1)} |`);
  console.log(`| gather + shading | | ${fmt(g.shadingGpuMs)} | |`);
  if (!timerQueries) console.log('EXT_disjoint_timer_query_webgl2 is missing here: GPU ms are n/a.');
  return result;
}

/** Part (b): GI with 1000 emitters against 10 (no lights). */
async function partB(page: Page, o: GiBenchOptions) {
  // A 10 % goal needs more rounds than the 2× one.
  const b = await interleaved(
    page,
    { many: denseCase(o, 1000, 0, true), few: denseCase(o, 10, 0, true) },
    2 * o.frames,
  );
  const [many, few] = [b['many']!, b['few']!];
  const result = {
    emitters1000Ms: many.ms,
    emitters10Ms: few.ms,
    emitters1000Over10: many.ms / few.ms,
    emitters1000CpuMs: many.cpuMs,
    emitters10CpuMs: few.cpuMs,
    emitters1000Over10Cpu: ratio(many.cpuMs, few.cpuMs),
    framesB: { many: many.times, few: few.times },
    cpuFramesB: { many: many.cpuTimes, few: few.cpuTimes },
  };
  console.log('\n| GI, emitters (no lights) | wall ms | ratio | GPU-process CPU ms | ratio | goal |');
  console.log('| --- | ---: | ---: | ---: | ---: | ---: |');
  console.log(`| GI, 10 emitters | ${fmt(few.ms)} | | ${fmt(few.cpuMs)} | | |`);
  console.log(
    `| GI, 1000 emitters | ${fmt(many.ms)} | ${fmt(result.emitters1000Over10, 2)}× | ${fmt(many.cpuMs)} | ${fmt(result.emitters1000Over10Cpu, 2)}× | ≤ 1.1× |`,
  );
  return result;
}

/** Runs the parts asked for on a page of their own, prints tables and returns the figures for the JSON. */
export async function giBenchmarks(browser: Browser, baseUrl: string, o: GiBenchOptions) {
  const page = await browser.newPage({
    viewport: { width: o.width, height: o.height },
    deviceScaleFactor: 1,
  });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
  await page.goto(`${baseUrl}gi-bench/`);
  await page.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true);
  const teardown = () => page.evaluate(() => (window as unknown as W).giBench.teardown());
  const parts = o.parts ?? ['a', 'b'];
  try {
    const a = parts.includes('a') ? await partA(page, o) : null;
    await teardown();
    const b = parts.includes('b') ? await partB(page, o) : null;
    await teardown();
    return { width: o.width, height: o.height, ...a, ...b };
  } finally {
    await page.close();
  }
}
