// Client benchmark: frame time of the decla.red web client with ~16 characters on screen (bots and
// the player around one planet), in headless Chromium against the built server and client.
// Usage: pnpm --filter @decla-red/game bench [--width 1280 --height 720 --seconds 20] [--compare-gi]
// --compare-gi: the "GI lighting" setting off and on in alternating phases of the same session
// (same server, same bots), frame time of each and their ratio (goal ≤ 2×).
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
    'compare-gi': { type: 'boolean', default: false },
    // --compare-gi: phases per setting (alternating off/on) and seconds of warm-up after a switch.
    rounds: { type: 'string', default: '3' },
    settle: { type: 'string', default: '3' },
  },
});
const width = Number(flags.width);
const height = Number(flags.height);
const seconds = Number(flags.seconds);
const bots = Number(flags.bots);

type Hook = {
  __game: {
    frame(): { characters: unknown[] } | null;
    stats: { frames: number; lastFrameMs: number; frameTimes: readonly number[] };
    state(): { setSetting(key: 'gi', value: boolean): void };
  };
};

const mean = (xs: number[]) => xs.reduce((a, b) => a + b, 0) / Math.max(1, xs.length);
function quantile(xs: number[], q: number): number {
  const sorted = [...xs].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] ?? 0;
}

// One planet in a 1000-unit world keeps every character within the fair view of the player.
const server = await startGameServer(['--bot-count', String(bots), '--world-size', '1000', '--seed', '3']);
const browser = await chromium.launch({
  executablePath: process.env['CHROMIUM_PATH'] ?? '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  await page.addInitScript(() => localStorage.setItem('decla.red/name', 'bench'));
  // Main-thread JS per frame: every animation-frame callback is timed (r3f's loop, the game's
  // frame work, the scene's useFrame writes and the draw calls it issues; the GPU's work is not).
  await page.addInitScript(() => {
    const w = window as unknown as { __mainThreadMs: number[] };
    w.__mainThreadMs = [];
    let frameMs = 0;
    let frameTime = Number.NaN;
    const raf = window.requestAnimationFrame.bind(window);
    window.requestAnimationFrame = (callback) =>
      raf((time) => {
        // All callbacks of one frame get the same time: sum them, store the sum once per frame.
        if (time !== frameTime) {
          if (!Number.isNaN(frameTime)) w.__mainThreadMs.push(frameMs);
          if (w.__mainThreadMs.length > 600) w.__mainThreadMs.shift();
          frameTime = time;
          frameMs = 0;
        }
        const start = performance.now();
        try {
          callback(time);
        } finally {
          frameMs += performance.now() - start;
        }
      });
  });
  // `?debug` turns on the client's debug handle, `window.__game` (apps/game/src/debug/).
  await page.goto(server.url('/?debug'));
  await page.getByRole('button', { name: 'Quick play' }).click();
  await page.waitForFunction(
    () => (window as unknown as { __game: { stats: { frames: number } } }).__game.stats.frames > 5,
    null,
    {
      timeout: 120_000,
    },
  );
  /** Frame times over `secs` seconds from now, with characters on screen and HUD CPU sampled. */
  const measure = async (secs: number) => {
    const first = await page.evaluate(() => {
      (window as unknown as { __mainThreadMs: number[] }).__mainThreadMs.length = 0;
      return (window as unknown as Hook).__game.stats.frames;
    });
    const seen: number[] = [];
    const cpu: number[] = [];
    for (let s = 0; s < secs * 4; s++) {
      await page.waitForTimeout(250);
      const sample = await page.evaluate(() => {
        const hook = (window as unknown as Hook).__game;
        return { characters: hook.frame()?.characters.length ?? 0, cpu: hook.stats.lastFrameMs };
      });
      seen.push(sample.characters);
      cpu.push(sample.cpu);
    }
    // frameTimes keeps the last 600 frames (plenty at these frame rates): take the window's ones.
    const times = await page.evaluate((since) => {
      const { frames, frameTimes } = (window as unknown as Hook).__game.stats;
      return frameTimes.slice(Math.max(0, frameTimes.length - (frames - since)));
    }, first);
    const main = await page.evaluate(() => [
      ...(window as unknown as { __mainThreadMs: number[] }).__mainThreadMs,
    ]);
    return { times, seen, cpu, main };
  };
  const setGi = async (on: boolean) => {
    await page.evaluate((v) => (window as unknown as Hook).__game.state().setSetting('gi', v), on);
    // Rebuilt GPU objects and compiled programs: wait for frames again, then let them settle.
    const frames = await page.evaluate(() => (window as unknown as Hook).__game.stats.frames);
    await page.waitForFunction((f) => (window as unknown as Hook).__game.stats.frames > f + 5, frames, {
      timeout: 120_000,
    });
    await page.waitForTimeout(Number(flags.settle) * 1000);
  };
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return info && gl ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });
  const summary = (m: { times: number[]; seen: number[]; cpu: number[]; main?: number[] }) => ({
    frames: m.times.length,
    charactersOnScreenMean: mean(m.seen),
    charactersOnScreenMin: Math.min(...m.seen),
    frameMsMean: mean(m.times),
    frameMsP50: quantile(m.times, 0.5),
    frameMsP95: quantile(m.times, 0.95),
    fps: m.times.length > 0 ? 1000 / mean(m.times) : 0,
    cpuHudMsMean: mean(m.cpu),
    mainThreadMsP50: quantile(m.main ?? [], 0.5),
    mainThreadMsP95: quantile(m.main ?? [], 0.95),
  });
  let result: object;
  if (flags['compare-gi']) {
    // Compile the GI programs once before timing anything.
    await setGi(true);
    await setGi(false);
    const runs = {
      off: [] as Awaited<ReturnType<typeof measure>>[],
      on: [] as Awaited<ReturnType<typeof measure>>[],
    };
    const rounds = Number(flags.rounds);
    for (let r = 0; r < rounds; r++)
      // Alternate the order so a drifting load favours neither.
      for (const on of r % 2 ? [true, false] : [false, true]) {
        await setGi(on);
        runs[on ? 'on' : 'off'].push(await measure(seconds / rounds));
      }
    await setGi(false);
    const join = (ms: Awaited<ReturnType<typeof measure>>[]) => ({
      times: ms.flatMap((m) => m.times),
      seen: ms.flatMap((m) => m.seen),
      cpu: ms.flatMap((m) => m.cpu),
    });
    const off = summary(join(runs.off));
    const on = summary(join(runs.on));
    const phaseMeans = { off: runs.off.map((m) => mean(m.times)), on: runs.on.map((m) => mean(m.times)) };
    result = {
      width,
      height,
      seconds,
      rounds,
      direct: off,
      gi: on,
      giOverDirectFrameMs: on.frameMsMean / off.frameMsMean,
      giOverDirectFrameMsP50: on.frameMsP50 / off.frameMsP50,
      directFps: off.fps,
      giFps: on.fps,
      phaseFrameMsMeans: phaseMeans,
      goal: '≤ 2×',
      renderer,
    };
    console.log(
      `\n| decla.red client, ${width}×${height} | frames | frame ms mean | p50 | p95 | fps | ratio (mean) | goal |`,
    );
    console.log('| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |');
    for (const [name, m] of [
      ['direct lights', off],
      ['GI lighting', on],
    ] as const)
      console.log(
        `| ${name} | ${m.frames} | ${m.frameMsMean.toFixed(1)} | ${m.frameMsP50.toFixed(1)} | ${m.frameMsP95.toFixed(1)} | ${m.fps.toFixed(1)} | ${m === on ? `${(on.frameMsMean / off.frameMsMean).toFixed(2)}×` : ''} | ${m === on ? '≤ 2×' : ''} |`,
      );
    console.log(
      `characters on screen: ${off.charactersOnScreenMean.toFixed(1)} / ${on.charactersOnScreenMean.toFixed(1)}; ${renderer}`,
    );
  } else {
    const m = summary(await measure(seconds));
    result = { width, height, seconds, ...m, renderer };
    console.log(
      `decla.red client, ${width}×${height}, ${m.charactersOnScreenMean.toFixed(1)} characters on screen (min ${m.charactersOnScreenMin}):`,
    );
    console.log(
      `  frame time mean ${m.frameMsMean.toFixed(1)} ms, p50 ${m.frameMsP50.toFixed(1)} ms, p95 ${m.frameMsP95.toFixed(1)} ms (${m.fps.toFixed(1)} fps); HUD + overlay CPU per frame ${m.cpuHudMsMean.toFixed(2)} ms; main-thread JS per frame p50 ${m.mainThreadMsP50.toFixed(2)} ms, p95 ${m.mainThreadMsP95.toFixed(2)} ms; ${renderer}`,
    );
  }
  const out = resolve(import.meta.dirname, '../bench-results');
  mkdirSync(out, { recursive: true });
  writeFileSync(
    resolve(out, flags['compare-gi'] ? 'game-gi.json' : 'game-frame-time.json'),
    `${JSON.stringify(result, null, 2)}\n`,
  );
  console.log(JSON.stringify(result));
} finally {
  await browser.close();
  await server.stop();
}
