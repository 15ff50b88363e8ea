// Main-thread and per-frame cost of the frame pipeline, before against after in one run: serves a
// second build of e2e/dist (`--before <dir>`, e.g. a copy of dist built at an older commit) beside
// the current one and interleaves their frames on the same scenes, so a changing machine load hits
// both alike. Prints wall ms, stats.cpuMs, draw calls and uploaded bytes per frame.
// Usage: node --experimental-strip-types bench/pipeline.ts [--before /tmp/dist-before] [--frames 7]
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium, type Page } from '@playwright/test';
import { scene } from './lights.ts';
import { median } from './median.ts';
import { serveStatic } from './serve.ts';

const { values: flags } = parseArgs({
  options: {
    before: { type: 'string', default: '' },
    frames: { type: 'string', default: '7' },
    width: { type: 'string', default: '1920' },
    height: { type: 'string', default: '1080' },
    seed: { type: 'string', default: '1' },
    // 1-pixel read-backs after the field and at the end split the frame by stage; they stall the
    // CPU inside render(), so cpuMs then includes the field's GPU time (time cpuMs without it).
    profile: { type: 'boolean', default: false },
    // Scenes to run: objects×lights@range, comma-separated.
    scenes: { type: 'string', default: '1000x16@50,1000x1024@50,10000x4096@50' },
  },
});
const frames = Number(flags.frames);
const width = Number(flags.width);
const height = Number(flags.height);

interface BenchApi {
  setup(variant: string, scene: object, sdf2d: object): Promise<boolean>;
  use(variant: string): void;
  run(frames: number): number[];
  teardown(variant?: string): void;
  stats(): Record<string, number>;
}
type W = { bench: BenchApi };

const builds = [
  ...(flags.before ? [{ name: 'before', root: resolve(flags.before) }] : []),
  { name: 'after', root: resolve(import.meta.dirname, '../dist') },
];
const servers = await Promise.all(builds.map((b) => serveStatic(b.root)));
const browser = await chromium.launch({
  executablePath: process.env['CHROMIUM_PATH'] ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const sdf2d = { tileMultiplier: 8, circleSteps: [1, 2, 4, 8, 16] };
const keys = [
  'wallMs',
  'cpuMs',
  'drawCalls',
  'uploadedBytes',
  'maxLightsPerTile',
  'averageLightsPerTile',
  'distanceMs',
  'lightsMs',
];
try {
  const pages: Page[] = [];
  for (const [i, s] of servers.entries()) {
    const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
    page.on('pageerror', (e) => console.error(`${builds[i]!.name} page error:`, e.message));
    await page.goto(`${s.url}sdf-bench/${flags.profile ? '?profile' : ''}`);
    await page.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true);
    pages.push(page);
  }
  console.log(
    `| scene (${width}×${height}) | build | wall ms | cpuMs | draw calls | uploaded bytes | max / mean lights per tile | field ms | light sums + shading ms |`,
  );
  console.log('| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
  const out: Record<string, Record<string, Record<string, number>>> = {};
  for (const spec of String(flags.scenes).split(',')) {
    const [counts, range] = spec.split('@');
    const [objects, lights] = counts!.split('x').map(Number);
    const sc = scene(width, height, objects!, lights!, Number(range), Number(flags.seed));
    for (const p of pages)
      await p.evaluate(([x, c]) => (window as unknown as W).bench.setup('tiled', x, c), [sc, sdf2d] as const);
    const per = pages.map(() => Object.fromEntries(keys.map((k) => [k, [] as number[]])));
    // Two warm-up frames, then alternate the order of the builds every round.
    for (let f = -2; f < frames; f++)
      for (const i of f % 2 ? [...pages.keys()].reverse() : [...pages.keys()]) {
        const r = await pages[i]!.evaluate(() => {
          const b = (window as unknown as W).bench;
          const wall = b.run(1)[0]!;
          return { wallMs: wall, ...b.stats() };
        });
        if (f < 0) continue;
        for (const k of keys) per[i]![k]!.push(Number((r as Record<string, number>)[k] ?? Number.NaN));
      }
    out[spec] = {};
    for (const [i, b] of builds.entries()) {
      const m = Object.fromEntries(keys.map((k) => [k, median(per[i]![k]!)]));
      out[spec][b.name] = m;
      const fmt = (x: number | undefined, d = 1) => (Number.isFinite(x) ? x!.toFixed(d) : 'n/a');
      console.log(
        `| ${objects} objects + ${lights} lights, range ${range} | ${b.name} | ${fmt(m['wallMs'])} | ${fmt(m['cpuMs'], 2)} | ${fmt(m['drawCalls'], 0)} | ${fmt(m['uploadedBytes'], 0)} | ${m['maxLightsPerTile']} / ${fmt(m['averageLightsPerTile'])} | ${fmt(m['distanceMs'])} | ${fmt(m['lightsMs'])} |`,
      );
    }
    for (const p of pages) await p.evaluate(() => (window as unknown as W).bench.teardown());
  }
  console.log(JSON.stringify({ pipeline: out }));
} finally {
  await browser.close();
  for (const s of servers) await s.close();
}
