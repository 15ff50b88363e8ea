// Many-lights benchmarks, run by render.ts on the same page: (a) 1024 ranged lights against 16 on
// 1000 objects at 1920×1080, (b) 256 against 8 on the dense scene, and a light-count sweep 1…4096
// beside sdf-2d's (which has no per-tile light lists and stops at 16). Frames of the compared
// scenes are interleaved so a changing machine load hits both alike.
import type { Browser, Page } from '@playwright/test';
import { median } from './median.ts';
import type { Sdf2dConfig } from './sdf2d-configs.ts';

/** The part of e2e/pages/sdf-bench's window API used here. */
interface BenchApi {
  setup(variant: string, scene: object, sdf2d: Sdf2dConfig): Promise<boolean>;
  use(variant: string): void;
  run(frames: number): number[];
  teardown(variant?: string): void;
  stats(): Record<string, number>;
}
type W = { bench: BenchApi };

export interface LightBenchOptions {
  width: number;
  height: number;
  frames: number;
  sweepFrames: number;
  sweep: number[];
  /** sdf-2d's points of the sweep (it has a light cap of 16 per frame). */
  sdf2dSweep: number[];
  seed: number;
  /** sdf-2d's tiling (bench/sdf2d-configs.ts). */
  sdf2d: Sdf2dConfig;
  /** Page query: `settings=` for the tiled variant, `alt=` for a second one timed in the same rounds. */
  query: string;
  /** Whether `alt=` is set: (a) and (b) then also time the many-light scene with those settings. */
  alt: boolean;
  /** Which parts run: 'a', 'b', 'sweep'. */
  parts: string[];
}

export interface LightBenchRow {
  name: string;
  lights: number;
  objects: number;
  ms: number;
  maxLightsPerTile: number;
  averageLightsPerTile: number;
  /** Light types in the light program that drew (all of them, or a variant's). */
  programTypes: number;
}

/** A seeded scene: `objects` circles and `lights` ranged circle lights spread over the view. */
export function scene(
  width: number,
  height: number,
  objects: number,
  lights: number,
  range: number,
  seed: number,
) {
  // Two streams: the objects depend only on (seed, objects), so the many- and few-light scenes of
  // one comparison draw exactly the same objects.
  const stream = (start: number) => {
    let s = start;
    return () => {
      s = (s * 16807) % 2147483647;
      return s / 2147483647;
    };
  };
  let rnd = stream(seed * 7919 + objects * 31);
  const unit = height / 1080;
  const circles = Array.from({ length: objects }, () => [
    rnd() * width,
    rnd() * height,
    (6 + rnd() * 24) * unit,
  ]);
  const hues = [
    [1, 0.8, 0.6],
    [0.6, 0.75, 1],
    [1, 0.6, 0.9],
    [0.7, 1, 0.7],
  ];
  rnd = stream(seed * 104729 + lights);
  // A jittered grid (one light at a random point of each cell, as three-flatland's demo spreads
  // them): uniform density without random clumps, so at range 50 no tile of (a) sees more than 16.
  const cols = Math.max(1, Math.round(Math.sqrt((lights * width) / height)));
  const rows = Math.max(1, Math.ceil(lights / cols));
  const lightList = Array.from({ length: lights }, (_, i) => {
    const c = hues[i % hues.length]!;
    const x = ((i % cols) + rnd()) * (width / cols);
    const y = (Math.floor(i / cols) + rnd()) * (height / rows);
    // sdf-2d intensity units (× 1500 in three-sdf2d): bright within the range.
    return [x, y, c[0], c[1], c[2], 0.02];
  });
  return {
    width,
    height,
    circles,
    lights: lightList,
    lightRange: range,
    shadowTraceCount: 16,
    distanceScale: 1,
    coverage: false,
  };
}

/** Times several (variant, scene) pairs with interleaved frames; returns median ms and stats. */
async function interleaved(
  page: Page,
  cases: { key: string; variant: string; scene: object }[],
  frames: number,
  sdf2d: Sdf2dConfig,
) {
  // Each case gets its own page variant slot: the page keys actives by variant name.
  for (const c of cases)
    await page.evaluate(([v, sc, st]) => (window as unknown as W).bench.setup(v, sc, st), [
      c.variant,
      c.scene,
      sdf2d,
    ] as const);
  const run = (v: string, n: number) =>
    page.evaluate(
      ([x, k]) => {
        const b = (window as unknown as W).bench;
        b.use(x);
        return b.run(k);
      },
      [v, n] as const,
    );
  for (const c of cases) await run(c.variant, 1);
  const times = new Map(cases.map((c) => [c.key, [] as number[]]));
  for (let i = 0; i < frames; i++)
    for (const c of cases) times.get(c.key)!.push(...(await run(c.variant, 1)));
  const out = new Map<string, { ms: number; stats: Record<string, number> }>();
  for (const c of cases) {
    await page.evaluate((x) => (window as unknown as W).bench.use(x), c.variant);
    const stats = await page.evaluate(() => (window as unknown as W).bench.stats());
    out.set(c.key, { ms: median(times.get(c.key)!), stats });
  }
  await page.evaluate(() => (window as unknown as W).bench.teardown());
  return out;
}

/** One comparison: many lights against few on the same objects, same range. */
async function ratio(
  page: Page,
  name: string,
  objects: number,
  many: number,
  few: number,
  range: number,
  o: LightBenchOptions,
) {
  const manyScene = scene(o.width, o.height, objects, many, range, o.seed);
  const fewScene = scene(o.width, o.height, objects, few, range, o.seed);
  const cases = [
    { key: 'many', variant: 'tiled', scene: manyScene },
    { key: 'few', variant: 'tiled:few', scene: fewScene },
  ];
  if (o.alt) cases.push({ key: 'alt', variant: 'tiledAlt', scene: manyScene });
  const result = await interleaved(page, cases, o.frames, o.sdf2d);
  const row = (lights: number, key: string): LightBenchRow => {
    const r = result.get(key)!;
    return {
      name,
      lights,
      objects,
      ms: r.ms,
      maxLightsPerTile: r.stats['maxLightsPerTile'] ?? 0,
      averageLightsPerTile: r.stats['averageLightsPerTile'] ?? 0,
      programTypes: r.stats['lightProgramTypes'] ?? 0,
    };
  };
  const rows = [row(many, 'many'), row(few, 'few')];
  const alt = o.alt ? row(many, 'alt') : null;
  return {
    name,
    range,
    rows,
    ratio: rows[0]!.ms / rows[1]!.ms,
    ...(alt ? { alt, altRatio: alt.ms / rows[1]!.ms } : {}),
  };
}

/** Runs (a), (b) and the sweep on a page of its own and prints tables; returns everything for the JSON. */
export async function lightBenchmarks(browser: Browser, baseUrl: string, o: LightBenchOptions) {
  const page = await browser.newPage({
    viewport: { width: o.width, height: o.height },
    deviceScaleFactor: 1,
  });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
  await page.goto(`${baseUrl}sdf-bench/?${o.query}`);
  await page.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true);
  try {
    return await benchmarks(page, o);
  } finally {
    await page.close();
  }
}

async function benchmarks(page: Page, o: LightBenchOptions) {
  const a = o.parts.includes('a')
    ? await ratio(page, 'a: 1024 vs 16 lights, 1000 objects', 1000, 1024, 16, 50, o)
    : null;
  const b = o.parts.includes('b')
    ? await ratio(page, 'b: 256 vs 8 lights, dense scene (2000 objects)', 2000, 256, 8, 80, o)
    : null;
  const sweep: { lights: number; variant: string; ms: number; maxLightsPerTile: number }[] = [];
  for (const n of o.parts.includes('sweep') ? o.sweep : []) {
    const cases = [{ key: 'tiled', variant: 'tiled', scene: scene(o.width, o.height, 1000, n, 50, o.seed) }];
    if (o.sdf2dSweep.includes(n))
      cases.push({ key: 'sdf2d', variant: 'sdf2d', scene: scene(o.width, o.height, 1000, n, 0, o.seed) });
    for (const [key, r] of await interleaved(page, cases, o.sweepFrames, o.sdf2d)) {
      sweep.push({ lights: n, variant: key, ms: r.ms, maxLightsPerTile: r.stats['maxLightsPerTile'] ?? 0 });
      console.log(`light sweep ${String(n).padStart(5)} ${key.padEnd(6)} ${r.ms.toFixed(1)} ms`);
    }
  }
  console.log(
    '\n| light benchmark | lights | ms | max / mean lights per tile | light program types | ratio (goal) |',
  );
  console.log('| --- | ---: | ---: | ---: | ---: | ---: |');
  for (const [c, goal] of [
    [a, 2],
    [b, 2.5],
  ] as const) {
    if (!c) continue;
    const cell = (r: LightBenchRow) =>
      `| ${c.name} | ${r.lights} | ${r.ms.toFixed(1)} | ${r.maxLightsPerTile} / ${r.averageLightsPerTile.toFixed(1)} | ${r.programTypes} |`;
    for (const r of c.rows)
      console.log(`${cell(r)} ${r === c.rows[0] ? `${c.ratio.toFixed(2)}× (≤ ${goal}×)` : ''} |`);
    if (c.alt) console.log(`${cell(c.alt)} alt: ${c.altRatio!.toFixed(2)}× |`);
  }
  if (sweep.length)
    console.log('\n| lights | three-sdf2d ms (range 50) | sdf-2d ms (no range) |\n| ---: | ---: | ---: |');
  for (const n of sweep.length ? o.sweep : []) {
    const t = sweep.find((s) => s.lights === n && s.variant === 'tiled');
    const s = sweep.find((x) => x.lights === n && x.variant === 'sdf2d');
    console.log(`| ${n} | ${t?.ms.toFixed(1) ?? '–'} | ${s?.ms.toFixed(1) ?? '–'} |`);
  }
  return { a, b, sweep };
}
