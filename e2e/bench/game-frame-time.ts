// Client benchmark: frame time of the decla.red web client with ~16 characters on screen (bots and
// the player around one planet), in headless Chromium against the built server and client.
// Usage: pnpm --filter @decla-red/game bench [--width 1280 --height 720 --seconds 20]
// Build first: game-core, server and game. Prints a summary; the last line is one JSON object.
import { mkdirSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { parseArgs } from 'node:util';
import { chromium } from '@playwright/test';
import { startGameServer } from '../support/servers.ts';

const { values: flags } = parseArgs({
  options: {
    width: { type: 'string', default: '1280' },
    height: { type: 'string', default: '720' },
    seconds: { type: 'string', default: '20' },
    // Bots spread around the planet; about half are within the fair view, so 32 puts ~16 on screen.
    bots: { type: 'string', default: '32' },
  },
});
const width = Number(flags.width);
const height = Number(flags.height);
const seconds = Number(flags.seconds);
const bots = Number(flags.bots);

// One planet in a 1000-unit world keeps every character within the fair view of the player.
const server = await startGameServer(['--bot-count', String(bots), '--world-size', '1000', '--seed', '3']);
const browser = await chromium.launch({
  executablePath: process.env['CHROMIUM_PATH'] ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  await page.addInitScript(() => localStorage.setItem('decla.red/name', 'bench'));
  await page.goto(server.url('/'));
  await page.getByRole('button', { name: 'Quick play' }).click();
  await page.waitForFunction(
    () => (window as unknown as { __game: { stats: { frames: number } } }).__game.stats.frames > 5,
    null,
    {
      timeout: 120_000,
    },
  );
  // Warm-up over (shader variants compiled): measure from here.
  await page.evaluate(() => {
    const stats = (window as unknown as { __game: { stats: { frameTimes: number[] } } }).__game.stats;
    stats.frameTimes.length = 0;
  });
  const seen: number[] = [];
  const cpu: number[] = [];
  for (let s = 0; s < seconds * 4; s++) {
    await page.waitForTimeout(250);
    const sample = await page.evaluate(() => {
      const hook = (
        window as unknown as {
          __game: { frame(): { characters: unknown[] } | null; stats: { lastFrameMs: number } };
        }
      ).__game;
      return { characters: hook.frame()?.characters.length ?? 0, cpu: hook.stats.lastFrameMs };
    });
    seen.push(sample.characters);
    cpu.push(sample.cpu);
  }
  const times = await page.evaluate(
    () => (window as unknown as { __game: { stats: { frameTimes: number[] } } }).__game.stats.frameTimes,
  );
  const sorted = [...times].sort((a, b) => a - b);
  const pick = (q: number) => sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? 0;
  const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
  const result = {
    width,
    height,
    seconds,
    frames: times.length,
    charactersOnScreenMean: mean(seen),
    charactersOnScreenMin: Math.min(...seen),
    frameMsMean: mean(times),
    frameMsP50: pick(0.5),
    frameMsP95: pick(0.95),
    fps: times.length > 0 ? 1000 / mean(times) : 0,
    cpuHudMsMean: mean(cpu),
    renderer: await page.evaluate(() => {
      const gl = document.createElement('canvas').getContext('webgl2');
      const info = gl?.getExtension('WEBGL_debug_renderer_info');
      return info && gl ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
    }),
  };
  console.log(
    `decla.red client, ${width}×${height}, ${result.charactersOnScreenMean.toFixed(1)} characters on screen (min ${result.charactersOnScreenMin}):`,
  );
  console.log(
    `  frame time mean ${result.frameMsMean.toFixed(1)} ms, p50 ${result.frameMsP50.toFixed(1)} ms, p95 ${result.frameMsP95.toFixed(1)} ms (${result.fps.toFixed(1)} fps); HUD + overlay CPU per frame ${result.cpuHudMsMean.toFixed(2)} ms; ${result.renderer}`,
  );
  const out = resolve(import.meta.dirname, '../bench-results');
  mkdirSync(out, { recursive: true });
  writeFileSync(resolve(out, 'game-frame-time.json'), `${JSON.stringify(result, null, 2)}\n`);
  console.log(JSON.stringify(result));
} finally {
  await browser.close();
  await server.stop();
}
