// GI benchmarks, run by render.ts: (a) the dense scene at 1920×1080 with 8 lights, GI on against
// the direct path; (b) GI with 1000 emissive circles against 10; (c) per-cascade times. Frames of
// compared cases are interleaved so a changing machine load hits both alike.
import type { Browser, Page } from '@playwright/test';

/** The part of e2e/pages/gi-bench's window API used here. */
interface GiBenchApi {
  setup(key: string, c: object): Promise<boolean>;
  run(key: string, frames: number): number[];
  profile(key: string): { readBackMs: number[]; gpuMs: (number | null)[]; shadingGpuMs: number | null };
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

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = Math.floor(s.length / 2);
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

async function interleaved(page: Page, cases: Record<string, object>, frames: number) {
  for (const [key, c] of Object.entries(cases))
    await page.evaluate(([k, x]) => (window as unknown as W).giBench.setup(k, x), [key, c] as const);
  const run = (k: string, n: number) =>
    page.evaluate(([key, count]) => (window as unknown as W).giBench.run(key, count), [k, n] as const);
  for (const key of Object.keys(cases)) await run(key, 1);
  const times = new Map(Object.keys(cases).map((k) => [k, [] as number[]]));
  for (let i = 0; i < frames; i++)
    for (const key of Object.keys(cases)) times.get(key)!.push(...(await run(key, 1)));
  const out: Record<string, { ms: number; times: number[]; stats: Record<string, number> }> = {};
  for (const key of Object.keys(cases)) {
    const { stats } = await page.evaluate((k) => (window as unknown as W).giBench.info(k), key);
    out[key] = { ms: median(times.get(key)!), times: times.get(key)!, stats };
  }
  return out;
}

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
      o.frames,
    );
    await teardown();
    const result = {
      width: o.width,
      height: o.height,
      cascades: a['gi']!.stats['giCascades'] ?? 0,
      probes: [a['gi']!.stats['giProbesX'] ?? 0, a['gi']!.stats['giProbesY'] ?? 0],
      directMs: a['direct']!.ms,
      giMs: a['gi']!.ms,
      giOverDirect: a['gi']!.ms / a['direct']!.ms,
      emitters1000Ms: b['many']!.ms,
      emitters10Ms: b['few']!.ms,
      emitters1000Over10: b['many']!.ms / b['few']!.ms,
      // Index = cascade (0 finest): read-back synchronised, and RendererInsights' timer queries.
      cascadeMs,
      cascadeGpuMs: last.gpuMs,
      shadingAfterGiGpuMs: last.shadingGpuMs,
      timerQueriesAvailable: timerQueries,
    };
    console.log(`\n| GI benchmark (${o.width}×${o.height}, dense scene) | ms | ratio (goal) |`);
    console.log('| --- | ---: | ---: |');
    console.log(`| direct path, 8 lights | ${result.directMs.toFixed(1)} | |`);
    console.log(
      `| GI (${result.cascades} cascades, ${result.probes.join('×')} probes), 8 lights + 10 emitters | ${result.giMs.toFixed(1)} | ${result.giOverDirect.toFixed(2)}× (≤ 2×) |`,
    );
    console.log(`| GI, 10 emitters | ${result.emitters10Ms.toFixed(1)} | |`);
    console.log(
      `| GI, 1000 emitters | ${result.emitters1000Ms.toFixed(1)} | ${result.emitters1000Over10.toFixed(2)}× (≤ 1.1×) |`,
    );
    const fmt = (x: number | null | undefined) => (typeof x === 'number' ? x.toFixed(1) : 'n/a');
    console.log('\n| cascade | ms (read-back synchronised) | GPU ms (RendererInsights timer queries) |');
    console.log('| ---: | ---: | ---: |');
    for (const [i, ms] of cascadeMs.entries())
      console.log(`| ${i} | ${ms.toFixed(1)} | ${fmt(last.gpuMs[i])} |`);
    console.log(`| gather + shading | | ${fmt(last.shadingGpuMs)} |`);
    if (!timerQueries) console.log('EXT_disjoint_timer_query_webgl2 is missing here: GPU ms are n/a.');
    return result;
  } finally {
    await page.close();
  }
}
