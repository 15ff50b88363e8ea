// Render benchmark: naive single pass vs memoised field vs memoised + tiles (three-sdf2d) vs sdf-2d 0.7.6,
// all in one headless Chromium. Usage: pnpm bench:render [--width 2560 --height 1080 --objects 200 ...]
// Prints a table and, as its last line, one JSON object; writes a chart and screenshots to e2e/bench-results/.
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium, type Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { sweepChart } from './chart.ts';
import { giBenchmarks } from './gi.ts';
import { lightBenchmarks } from './lights.ts';
import { configGrid, configLabel, fastestComplete, type Sdf2dConfig, stepsUpTo } from './sdf2d-configs.ts';
import { serveStatic } from './serve.ts';

const { values: flags } = parseArgs({
  options: {
    width: { type: 'string', default: '2560' },
    height: { type: 'string', default: '1080' },
    objects: { type: 'string', default: '200' },
    lights: { type: 'string', default: '2' },
    steps: { type: 'string', default: '16' },
    'distance-scale': { type: 'string', default: '1' },
    frames: { type: 'string', default: '10' },
    warmup: { type: 'string', default: '2' },
    'naive-frames': { type: 'string', default: '3' },
    'sweep-objects': { type: 'string', default: '50,200,500,1000,2000' },
    'sweep-lights': { type: 'string', default: '1,2,4,8,16,32' },
    'sweep-frames': { type: 'string', default: '5' },
    // sdf-2d's configurations tried (tiles per side × largest step); the fastest complete one races.
    'sdf2d-tiles': { type: 'string', default: '8,12,16,24' },
    'sdf2d-caps': { type: 'string', default: '16,32,64' },
    'sdf2d-grid-frames': { type: 'string', default: '3' },
    'sweep-variants': { type: 'string', default: 'tiled,sdf2d' },
    'no-sweep': { type: 'boolean', default: false },
    'no-naive': { type: 'boolean', default: false },
    // Skip (b), the memoised field as one tile: the slowest variant after naive (loaded machines).
    'no-memoised': { type: 'boolean', default: false },
    seed: { type: 'string', default: '1' },
    // JSON merged into the tiled variant's settings, e.g. '{"shadowScale":0.35}' (experiments).
    'tiled-settings': { type: 'string', default: '{}' },
    // JSON on top of those for a second tiled variant timed in the same rounds ("before/after").
    'tiled-alt': { type: 'string', default: '' },
    // Many-lights benchmarks (bench/lights.ts): their own page size, frames and sweep.
    'lights-width': { type: 'string', default: '1920' },
    'lights-height': { type: 'string', default: '1080' },
    'lights-frames': { type: 'string', default: '5' },
    'lights-sweep': { type: 'string', default: '1,4,16,64,256,1024,4096' },
    'lights-sweep-frames': { type: 'string', default: '3' },
    // Parts of the many-lights run: a, b, sweep (experiments time one alone).
    'lights-parts': { type: 'string', default: 'a,b,sweep' },
    'no-lights': { type: 'boolean', default: false },
    'only-lights': { type: 'boolean', default: false },
    // GI benchmarks (bench/gi.ts): 1920×1080 by default, their own frame count.
    'gi-width': { type: 'string', default: '1920' },
    'gi-height': { type: 'string', default: '1080' },
    'gi-frames': { type: 'string', default: '5' },
    'no-gi': { type: 'boolean', default: false },
    'only-gi': { type: 'boolean', default: false },
  },
});
const num = (k: keyof typeof flags) => Number(flags[k]);
const list = (k: keyof typeof flags) => String(flags[k]).split(',').map(Number);
const width = num('width');
const height = num('height');

type Variant = 'naive' | 'memoised' | 'tiled' | 'tiledAlt' | 'sdf2d';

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
type W = { bench: BenchApi; __ready?: boolean };

/** The thesis scene: random circles and coloured circle lights, seeded. */
function makeScene(objects: number, lights: number, coverage = false) {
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

const median = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const m = Math.floor(s.length / 2);
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};

/** Largest step of the reference sdf-2d configuration (8×8 tiles), checked to drop nothing below. */
const REFERENCE_CAP = 64;
/** sdf-2d's configuration for every later setup (the fastest complete one once measured). */
let sdf2dConfig: Sdf2dConfig = { tileMultiplier: 8, circleSteps: stepsUpTo(64) };
const setup = (page: Page, variant: Variant, scene: object, sdf2d = sdf2dConfig) =>
  page.evaluate(([v, sc, c]) => (window as unknown as W).bench.setup(v, sc, c), [
    variant,
    scene,
    sdf2d,
  ] as const);
const runFrames = (page: Page, variant: Variant, n: number): Promise<number[]> =>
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
async function timeInterleaved(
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

async function coverageOf(
  page: Page,
  variant: Variant,
  objects: number,
  lights: number,
  sdf2d = sdf2dConfig,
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

async function capture(page: Page, variant: Variant): Promise<PNG> {
  await setup(page, variant, makeScene(num('objects'), num('lights')));
  const url: string = await page.evaluate(() => (window as unknown as W).bench.capture());
  await page.evaluate(() => (window as unknown as W).bench.teardown());
  return PNG.sync.read(Buffer.from(url.split(',')[1]!, 'base64'));
}

function sideBySide(a: PNG, b: PNG): Buffer {
  const out = new PNG({ width: a.width + b.width, height: Math.max(a.height, b.height) });
  PNG.bitblt(a, out, 0, 0, a.width, a.height, 0, 0);
  PNG.bitblt(b, out, 0, 0, b.width, b.height, a.width, 0);
  return PNG.sync.write(out);
}

const results = resolve(import.meta.dirname, '../bench-results');
mkdirSync(results, { recursive: true });
const server = await serveStatic(resolve(import.meta.dirname, '../dist'));
const browser = await chromium.launch({
  executablePath: process.env['CHROMIUM_PATH'] ?? '/usr/bin/chromium',
  args: [
    '--no-sandbox',
    '--disable-background-networking',
    '--disable-component-update',
    '--no-first-run',
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist',
    '--disable-gpu-watchdog',
  ],
});
const alt = String(flags['tiled-alt']);
const query = `settings=${encodeURIComponent(String(flags['tiled-settings']))}${alt ? `&alt=${encodeURIComponent(alt)}` : ''}`;
try {
  // --only-lights skips the GI benchmarks too.
  const giResults =
    flags['no-gi'] || flags['only-lights']
      ? null
      : await giBenchmarks(browser, server.url, {
          width: num('gi-width'),
          height: num('gi-height'),
          frames: num('gi-frames'),
          seed: num('seed'),
          capture: (name, png) => writeFileSync(resolve(results, `${name}.png`), png),
        });
  if (flags['only-gi']) {
    writeFileSync(resolve(results, 'gi.json'), JSON.stringify(giResults, null, 2));
    console.log(JSON.stringify({ globalIllumination: giResults }));
    await browser.close();
    await server.close();
    process.exit(0);
  }
  const lightResults = flags['no-lights']
    ? null
    : await lightBenchmarks(browser, server.url, {
        width: num('lights-width'),
        height: num('lights-height'),
        frames: num('lights-frames'),
        sweepFrames: num('lights-sweep-frames'),
        sweep: list('lights-sweep'),
        sdf2dSweep: list('lights-sweep').filter((n) => n <= 16),
        seed: num('seed'),
        sdf2d: sdf2dConfig,
        query,
        alt: alt !== '',
        parts: String(flags['lights-parts']).split(','),
      });
  if (flags['only-lights']) {
    writeFileSync(resolve(results, 'lights.json'), JSON.stringify(lightResults, null, 2));
    console.log(JSON.stringify({ lights: lightResults }));
    await browser.close();
    await server.close();
    process.exit(0);
  }
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
  await page.goto(`${server.url}sdf-bench/?${query}`);
  await page.waitForFunction(() => (window as unknown as W).__ready === true);
  const objects = num('objects');
  const lights = num('lights');
  const thesis = makeScene(objects, lights);
  const rows: {
    variant: Variant;
    ms: number;
    times: number[];
    coverage: number;
    extra: number;
    stats: object;
  }[] = [];
  const timed = new Map<Variant, { ms: number; times: number[]; stats: object }>();
  if (!flags['no-naive']) {
    const naive = await timeInterleaved(page, ['naive'], thesis, Math.max(3, num('naive-frames')), 1);
    timed.set('naive', naive.get('naive')!);
  }
  // (c) sdf-2d at its best: time every configuration alone, keep the fastest that drops nothing
  // (coverage equal to one whose largest step exceeds the scene's circle count).
  const gridFrames = Math.max(1, num('sdf2d-grid-frames'));
  const grid = await fastestComplete(
    configGrid(list('sdf2d-tiles'), list('sdf2d-caps')),
    { tileMultiplier: 8, circleSteps: stepsUpTo(REFERENCE_CAP) },
    async (config) => {
      sdf2dConfig = config;
      const t = await timeInterleaved(page, ['tiled', 'sdf2d'], thesis, gridFrames, 1);
      return { ms: t.get('sdf2d')!.ms, tiledMs: t.get('tiled')!.ms };
    },
    (config) => coverageOf(page, 'sdf2d', objects, lights, config),
    // Same renderer, same pixels unless a circle is dropped from a tile: a few pixels of slack.
    1e-5,
  );
  for (const r of grid.results)
    console.log(
      `sdf-2d ${r.label.padEnd(26)} coverage ${(100 * r.coverage).toFixed(3).padStart(7)} %  ${
        r.ratio === null
          ? 'drops objects: not timed'
          : `${r.ms!.toFixed(0)} ms vs three-sdf2d ${r.tiledMs!.toFixed(0)} ms in the same rounds: ${r.ratio.toFixed(2)}×`
      }`,
    );
  sdf2dConfig = grid.chosen.config;
  console.log(
    `sdf-2d fastest complete: ${configLabel(sdf2dConfig)} (reference coverage ${(100 * grid.referenceCoverage).toFixed(3)} %)`,
  );
  const fast: Variant[] = [
    ...(flags['no-memoised'] ? [] : (['memoised'] as const)),
    'tiled',
    ...(alt ? (['tiledAlt'] as const) : []),
    'sdf2d',
  ];
  for (const [v, t] of await timeInterleaved(page, fast, thesis, Math.max(10, num('frames')), num('warmup')))
    timed.set(v, t);
  for (const [variant, t] of timed) {
    const c = await coverageOf(page, variant, objects, lights);
    rows.push({ variant, ...t, coverage: c.coverage, extra: c.extra });
    console.log(
      `${variant.padEnd(9)} ${t.ms.toFixed(1).padStart(9)} ms  coverage ${(100 * c.coverage).toFixed(3)} %  extra ${(100 * c.extra).toFixed(3)} %  frames ${t.times.map((x) => x.toFixed(0)).join(' ')}`,
    );
  }
  // Where a tiled frame's time goes: 1-pixel read-backs after the distance pass and at the end
  // (a separate page load: the read-backs themselves cost a little).
  await page.goto(`${server.url}sdf-bench/?profile&${query}`);
  await page.waitForFunction(() => (window as unknown as W).__ready === true);
  const splitOf = async (variant: 'tiled' | 'tiledAlt') => {
    await setup(page, variant, thesis);
    await runFrames(page, variant, num('warmup'));
    const distanceSplit: number[] = [];
    const lightsSplit: number[] = [];
    for (let i = 0; i < 5; i++) {
      await runFrames(page, variant, 1);
      const s = await page.evaluate(() => (window as unknown as W).bench.stats());
      distanceSplit.push(s['distanceMs']!);
      lightsSplit.push(s['lightsMs']!);
    }
    const result = { distanceMs: median(distanceSplit), lightsMs: median(lightsSplit) };
    console.log(
      `${variant} split: distance pass ${result.distanceMs.toFixed(1)} ms, light + shading ${result.lightsMs.toFixed(1)} ms`,
    );
    await page.evaluate(() => (window as unknown as W).bench.teardown());
    return result;
  };
  const split = await splitOf('tiled');
  const altSplit = alt ? await splitOf('tiledAlt') : null;
  writeFileSync(
    resolve(results, 'tiled-vs-sdf2d.png'),
    sideBySide(await capture(page, 'tiled'), await capture(page, 'sdf2d')),
  );

  const sweep: { axis: 'objects' | 'lights'; value: number; variant: Variant; ms: number }[] = [];
  if (!flags['no-sweep']) {
    const sweepFrames = num('sweep-frames');
    const point = async (axis: 'objects' | 'lights', value: number, scene: object) => {
      const chosen = String(flags['sweep-variants']).split(',') as Variant[];
      for (const [variant, t] of await timeInterleaved(page, chosen, scene, sweepFrames, 1)) {
        sweep.push({ axis, value, variant, ms: t.ms });
        console.log(
          `sweep ${axis.padEnd(7)} ${String(value).padStart(5)} ${variant.padEnd(9)} ${t.ms.toFixed(1)} ms`,
        );
      }
    };
    for (const n of list('sweep-objects')) await point('objects', n, makeScene(n, lights));
    for (const n of list('sweep-lights')) await point('lights', n, makeScene(objects, n));
    writeFileSync(resolve(results, 'sweep.svg'), sweepChart(sweep));
  }
  const ms = (v: Variant) => rows.find((r) => r.variant === v)?.ms ?? null;
  console.log('\n| variant | median ms | coverage | extra |\n| --- | ---: | ---: | ---: |');
  for (const r of rows)
    console.log(
      `| ${r.variant} | ${r.ms.toFixed(2)} | ${(100 * r.coverage).toFixed(3)} % | ${(100 * r.extra).toFixed(3)} % |`,
    );
  for (const v of ['tiled', 'tiledAlt'] as const)
    if (ms(v) && ms('sdf2d'))
      console.log(`(c) sdf-2d (${configLabel(sdf2dConfig)}) ÷ ${v}: ${(ms('sdf2d')! / ms(v)!).toFixed(2)}×`);
  const summary = {
    width,
    height,
    objects,
    lights,
    shadowTraceCount: num('steps'),
    distanceScale: num('distance-scale'),
    naiveMs: ms('naive'),
    memoisedMs: ms('memoised'),
    tiledMs: ms('tiled'),
    sdf2dMs: ms('sdf2d'),
    naiveOverTiled: ms('naive') && ms('tiled') ? ms('naive')! / ms('tiled')! : null,
    sdf2dOverTiled: ms('sdf2d') && ms('tiled') ? ms('sdf2d')! / ms('tiled')! : null,
    sdf2dConfig: { ...sdf2dConfig, label: configLabel(sdf2dConfig) },
    sdf2dGrid: grid.results.map(({ label, ms, tiledMs, ratio, coverage, complete }) => ({
      label,
      ms,
      tiledMs,
      ratio,
      coverage,
      complete,
    })),
    coverage: Object.fromEntries(rows.map((r) => [r.variant, r.coverage])),
    tiledStats: rows.find((r) => r.variant === 'tiled')?.stats ?? null,
    tiledSplit: split,
    ...(alt
      ? {
          tiledAlt: JSON.parse(alt) as unknown,
          tiledAltMs: ms('tiledAlt'),
          tiledAltSplit: altSplit,
          sdf2dOverTiledAlt: ms('sdf2d') && ms('tiledAlt') ? ms('sdf2d')! / ms('tiledAlt')! : null,
        }
      : {}),
    sweep,
    manyLights: lightResults,
    globalIllumination: giResults,
  };
  writeFileSync(resolve(results, 'render.json'), JSON.stringify(summary, null, 2));
  console.log(JSON.stringify(summary));
} finally {
  await browser.close();
  await server.close();
}
