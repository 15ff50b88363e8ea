// Render benchmark: naive single pass vs memoised field vs memoised + tiles (three-sdf2d) vs sdf-2d 0.7.6,
// all in one headless Chromium. Usage: pnpm bench:render [--width 2560 --height 1080 --objects 200 ...]
// Prints a table and, as its last line, one JSON object; writes a chart and screenshots to e2e/bench-results/.
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { chromium } from '@playwright/test';
import { sweepChart } from './chart.ts';
import { giBenchmarks } from './gi.ts';
import { lightBenchmarks } from './lights.ts';
import { median } from './median.ts';
import { flags, height, list, num, width } from './render-flags.ts';
import { configGrid, configLabel, fastestComplete, stepsUpTo } from './sdf2d-configs.ts';
import { serveStatic } from './serve.ts';
import {
  capture,
  coverageOf,
  makeScene,
  REFERENCE_CAP,
  runFrames,
  sdf2dChoice,
  setup,
  sideBySide,
  timeInterleaved,
  type Variant,
  type W,
} from './thesis-bench.ts';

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
          alt: flags['gi-alt'] ? (JSON.parse(String(flags['gi-alt'])) as object) : null,
          parts: String(flags['gi-parts']).split(','),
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
        sdf2d: sdf2dChoice.config,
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
      sdf2dChoice.config = config;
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
  sdf2dChoice.config = grid.chosen.config;
  console.log(
    `sdf-2d fastest complete: ${configLabel(sdf2dChoice.config)} (reference coverage ${(100 * grid.referenceCoverage).toFixed(3)} %)`,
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
      console.log(
        `(c) sdf-2d (${configLabel(sdf2dChoice.config)}) ÷ ${v}: ${(ms('sdf2d')! / ms(v)!).toFixed(2)}×`,
      );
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
    sdf2dConfig: { ...sdf2dChoice.config, label: configLabel(sdf2dChoice.config) },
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
