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
}

/** The dense scene of bench/lights.ts (b): 2000 seeded circles; `emitters` of them glow; `lights` ranged lights. */
function denseCase(o: GiBenchOptions, emitters: number, lights: number, gi: boolean) {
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
    settings: { globalIllumination: gi, distanceScale: 1, giBounce: 0.5 },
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

/** Runs (a)–(c) on a page of their own, prints tables and returns the figures for the JSON. */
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
  try {
    const a = await interleaved(
      page,
      { direct: denseCase(o, 10, 8, false), gi: denseCase(o, 10, 8, true) },
      o.frames,
    );
    if (o.capture) {
      for (const key of ['direct', 'gi']) {
        const url = await page.evaluate((k) => (window as unknown as W).giBench.capture(k), key);
        o.capture(`gi-${key}`, Buffer.from(url.split(',')[1]!, 'base64'));
      }
    }
    const runs: Awaited<ReturnType<GiBenchApi['profile']>>[] = [];
    for (let i = 0; i < 3; i++)
      runs.push(await page.evaluate(() => (window as unknown as W).giBench.profile('gi')));
    const { timerQueries } = await page.evaluate(() => (window as unknown as W).giBench.info('gi'));
    const cascadeMs = runs[0]!.readBackMs.map((_, i) => median(runs.map((r) => r.readBackMs[i]!)));
    const last = runs[runs.length - 1]!;
    await teardown();
    const b = await interleaved(
      page,
      { many: denseCase(o, 1000, 0, true), few: denseCase(o, 10, 0, true) },
      // A 10 % goal needs more rounds than the 2× one.
      2 * o.frames,
    );
    await teardown();
    const [direct, gi, many, few] = [a['direct']!, a['gi']!, b['many']!, b['few']!];
    const result = {
      width: o.width,
      height: o.height,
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
      emitters1000Ms: many.ms,
      emitters10Ms: few.ms,
      emitters1000Over10: many.ms / few.ms,
      emitters1000CpuMs: many.cpuMs,
      emitters10CpuMs: few.cpuMs,
      emitters1000Over10Cpu: ratio(many.cpuMs, few.cpuMs),
      frames: { direct: direct.times, gi: gi.times, many: many.times, few: few.times },
      cpuFrames: { direct: direct.cpuTimes, gi: gi.cpuTimes, many: many.cpuTimes, few: few.cpuTimes },
      // Index = cascade (0 finest): read-back synchronised, and RendererInsights' timer queries.
      cascadeMs,
      cascadeGpuMs: last.gpuMs,
      shadingAfterGiGpuMs: last.shadingGpuMs,
      distanceGpuMs: last.distanceGpuMs,
      lightSumsGpuMs: last.lightsGpuMs,
      timerQueriesAvailable: timerQueries,
    };
    const fmt = (x: number | null | undefined, digits = 1) =>
      typeof x === 'number' ? x.toFixed(digits) : 'n/a';
    console.log(
      `\n| GI benchmark (${o.width}×${o.height}, dense scene) | wall ms | ratio | GPU-process CPU ms | ratio | goal |`,
    );
    console.log('| --- | ---: | ---: | ---: | ---: | ---: |');
    console.log(`| direct path, 8 lights | ${fmt(direct.ms)} | | ${fmt(direct.cpuMs)} | | |`);
    console.log(
      `| GI (${result.cascades} cascades, ${result.probes.join('×')} probes), 8 lights + 10 emitters | ${fmt(gi.ms)} | ${fmt(result.giOverDirect, 2)}× | ${fmt(gi.cpuMs)} | ${fmt(result.giOverDirectCpu, 2)}× | ≤ 2× |`,
    );
    console.log(`| GI, 10 emitters | ${fmt(few.ms)} | | ${fmt(few.cpuMs)} | | |`);
    console.log(
      `| GI, 1000 emitters | ${fmt(many.ms)} | ${fmt(result.emitters1000Over10, 2)}× | ${fmt(many.cpuMs)} | ${fmt(result.emitters1000Over10Cpu, 2)}× | ≤ 1.1× |`,
    );
    console.log('\n| GI pass | ms (read-back synchronised) | GPU ms (RendererInsights timer queries) |');
    console.log('| --- | ---: | ---: |');
    console.log(`| distance (with emission) | | ${fmt(last.distanceGpuMs)} |`);
    console.log(`| light sums | | ${fmt(last.lightsGpuMs)} |`);
    for (const [i, ms] of cascadeMs.entries())
      console.log(`| cascade ${i} | ${ms.toFixed(1)} | ${fmt(last.gpuMs[i])} |`);
    console.log(`| gather + shading | | ${fmt(last.shadingGpuMs)} |`);
    if (!timerQueries) console.log('EXT_disjoint_timer_query_webgl2 is missing here: GPU ms are n/a.');
    return result;
  } finally {
    await page.close();
  }
}
