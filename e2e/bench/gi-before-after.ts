// GI against the direct path (bench/gi.ts part a) for a before build and the current one in one
// process, one after the other: `--before <dir>` is a copy of e2e/dist built at an older commit.
// Usage: node --experimental-strip-types bench/gi-before-after.ts --before /tmp/dist-before
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from '@playwright/test';
import { giBenchmarks } from './gi.ts';
import { serveStatic } from './serve.ts';

const { values: flags } = parseArgs({
  options: { before: { type: 'string', default: '' }, frames: { type: 'string', default: '3' } },
});
const builds = [
  ...(flags.before ? [{ name: 'before', root: resolve(flags.before) }] : []),
  { name: 'after', root: resolve(import.meta.dirname, '../dist') },
];
const browser = await chromium.launch({
  executablePath: process.env['CHROMIUM_PATH'] ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const out: Record<string, unknown> = {};
try {
  for (const b of builds) {
    const server = await serveStatic(b.root);
    console.log(`\n## ${b.name}`);
    out[b.name] = await giBenchmarks(browser, server.url, {
      width: 1920,
      height: 1080,
      frames: Number(flags.frames),
      seed: 1,
      parts: ['a'],
    });
    await server.close();
  }
  console.log(JSON.stringify({ gi: out }));
} finally {
  await browser.close();
}
