import type { Page } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { openLobby, quickPlay } from '../support/game-helpers.js';
import { startLatencyProxy } from '../support/latency-proxy.js';
import { brightnessGain, type Pixels, readPixels } from '../support/pixels.js';

// One planet, no bots: the player alone, standing on it.
test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'],
  viewport: { width: 480, height: 320 },
});

interface ShotView {
  frames: number;
  /** Own (predicted) projectiles in the frame, and those of the prediction itself. */
  own: number;
  inFlight: number;
  /** Canvas pixels of the own shot's light and of the drawn head; world units between them. */
  shot: { x: number; y: number } | null;
  head: { x: number; y: number } | null;
  /** Canvas pixels of the own character's origin (between the feet). */
  body: { x: number; y: number } | null;
  fromHead: number;
}

/** What the current frame holds of the own shot, mapped to canvas pixels. */
function shotView(page: Page): Promise<ShotView> {
  return page.evaluate(() => {
    const hook = (
      window as unknown as {
        __game: {
          stats: { frames: number };
          predictedShots(): { inFlight: number };
          frame(): {
            view: { x: number; y: number; width: number; height: number };
            projectiles: { id: string; x: number; y: number }[];
            characters: { isSelf: boolean; x: number; y: number; circles: { x: number; y: number }[] }[];
          } | null;
        };
      }
    ).__game;
    const frame = hook.frame();
    const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="world"]');
    const own = frame?.projectiles.filter((p) => p.id.startsWith('own:')) ?? [];
    const self = frame?.characters.find((c) => c.isSelf);
    const head = self?.circles[0];
    const shot = own[0];
    const w = canvas?.clientWidth ?? 0;
    const h = canvas?.clientHeight ?? 0;
    const k = frame ? Math.max(w / frame.view.width, h / frame.view.height) : 0;
    const toCanvas = (p: { x: number; y: number } | undefined) =>
      p && frame ? { x: w / 2 + (p.x - frame.view.x) * k, y: h / 2 - (p.y - frame.view.y) * k } : null;
    return {
      frames: hook.stats.frames,
      own: own.length,
      inFlight: hook.predictedShots().inFlight,
      shot: toCanvas(shot),
      head: toCanvas(head),
      body: toCanvas(self),
      fromHead: shot && head ? Math.hypot(shot.x - head.x, shot.y - head.y) : 0,
    };
  });
}

/** Pixels per world unit of the world canvas. */
function pixelsPerUnit(page: Page): Promise<number> {
  return page.evaluate(() => {
    const hook = (window as unknown as { __game: { frame(): { view: { width: number; height: number } } } })
      .__game;
    const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="world"]');
    const view = hook.frame().view;
    return canvas ? Math.max(canvas.clientWidth / view.width, canvas.clientHeight / view.height) : 0;
  });
}

test('with 150 ms of latency the own shot is drawn in the frame after the click, at the muzzle', async ({
  page,
  gameServer,
}) => {
  test.setTimeout(120_000);
  const proxy = await startLatencyProxy(gameServer, 75);
  try {
    await openLobby(page, proxy, 'Lagged');
    await quickPlay(page);
    // The round trip the client measured includes the proxy's 150 ms.
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { __game: { rtt(): number } }).__game.rtt()), {
        timeout: 20_000,
      })
      .toBeGreaterThan(140);
    // Let the character settle on the planet, aim to the right of the head.
    await page.waitForTimeout(1500);
    const canvas = page.locator('[data-testid="world"]');
    const box = await canvas.boundingBox();
    const start = await shotView(page);
    if (!box || !start.head || !start.body) throw new Error('own character not on screen');
    // Aim straight up from the planet (from the feet through the head), so the shot flies clear.
    const up = { x: start.head.x - start.body.x, y: start.head.y - start.body.y };
    const upLength = Math.hypot(up.x, up.y) || 1;
    await page.mouse.move(
      box.x + start.head.x + (up.x / upLength) * 120,
      box.y + start.head.y + (up.y / upLength) * 120,
    );
    // Time stops: frames are run one by one from here. Two frames before the click: the change
    // between them is what the scene does anyway (springs, lights) at the pixels the shot lights.
    await page.clock.install();
    // A pause time from the page's own clock, a little ahead; a busy page can still run past it
    // before the pause lands (a software-rendered frame takes a second), so take a fresh one then.
    for (let attempt = 1; ; attempt++) {
      const pageNow = await page.evaluate(() => Date.now());
      const paused = await page.clock.pauseAt(pageNow + 1500).then(
        () => true,
        (error: unknown) => {
          if (attempt >= 4 || !String(error).includes('to the past')) throw error;
          return false;
        },
      );
      if (paused) break;
    }
    await page.clock.runFor(50);
    const k = await pixelsPerUnit(page);
    const twoBefore = await readPixels(canvas);
    await page.clock.runFor(17);
    const before = await readPixels(canvas);
    await canvas.screenshot({ path: test.info().outputPath('frame-before-click.png') });
    const framesBefore = (await shotView(page)).frames;
    await page.evaluate(() => {
      const w = window as unknown as { pressed: boolean };
      w.pressed = false;
      addEventListener('pointerdown', () => (w.pressed = true), { capture: true });
    });
    await page.mouse.down();
    // Input reaches the page with a real frame; wait (in real time) until it has.
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { pressed: boolean }).pressed), { timeout: 5000 })
      .toBe(true);
    // One frame of game time; a busy machine may still be finishing it, so look again (bounded)
    // until the frame shows the shot. Without prediction it never would before the server's echo.
    await page.clock.runFor(17);
    let state = await shotView(page);
    for (let frame = 0; frame < 1 && state.own === 0; frame++) {
      await page.clock.runFor(17);
      state = await shotView(page);
    }
    // Time is stopped: reading again shows the same frame, once the compositor presented it.
    const probe = (after: Pixels, at: { x: number; y: number }) =>
      brightnessGain(before, after, at.x, at.y, 30 * k);
    let after = await readPixels(canvas);
    for (let read = 0; read < 3 && state.shot && probe(after, state.shot) < 4; read++) {
      await page.waitForTimeout(200);
      after = await readPixels(canvas);
    }
    await canvas.screenshot({ path: test.info().outputPath('frame-after-click.png') });
    await page.mouse.up();

    expect(state.frames - framesBefore).toBeLessThanOrEqual(2);
    expect(state.own).toBe(1);
    expect(state.inFlight).toBe(1);
    // The frame's own shot sits at the muzzle: 71 units from the drawn head centre plus up to two
    // frames of flight at 2500 u/s (the head springs and the drawn correction fades, so ±20).
    expect(state.fromHead).toBeGreaterThan(50);
    expect(state.fromHead).toBeLessThan(200);
    const shot = state.shot;
    const head = state.head;
    if (!shot || !head) throw new Error('no own shot or head in the frame');
    // Its light brightens the pixels around it: clearly more than the scene changed there in the
    // frame before; and of twelve points around the head at the shot's distance, the brightest
    // are toward the shot (the light is wide, so its neighbours 30° off get some too).
    const atShot = probe(after, shot);
    const sceneNoise = brightnessGain(twoBefore, before, shot.x, shot.y, 30 * k);
    const reach = Math.hypot(shot.x - head.x, shot.y - head.y);
    const toward = Math.atan2(shot.y - head.y, shot.x - head.x);
    const around = Array.from({ length: 12 }, (_, i) => {
      const a = toward + (i * Math.PI) / 6;
      return probe(after, { x: head.x + Math.cos(a) * reach, y: head.y + Math.sin(a) * reach });
    });
    const brightest = around.indexOf(Math.max(...around));
    const beside = Math.max(around[3] ?? 0, around[9] ?? 0);
    console.info(
      `predicted shot, 150 ms RTT: ${state.frames - framesBefore} frame(s) after the click, ` +
        `${state.fromHead.toFixed(0)} units from the head; brightness gain at the shot ${atShot.toFixed(1)}, ` +
        `same pixels a frame earlier ${sceneNoise.toFixed(1)}, around the head every 30° from the shot ` +
        `[${around.map((g) => g.toFixed(1)).join(', ')}] (0–255)`,
    );
    expect(atShot).toBeGreaterThan(4);
    // Scene change between two earlier frames reads 0–11 levels here (the own name tag now sits
    // above the character, toward an upward shot); the shot's own gain read 21–25 with it.
    expect(atShot).toBeGreaterThan(sceneNoise * 1.5 + 1);
    expect([0, 1, 11]).toContain(brightest);
    expect(atShot).toBeGreaterThan(beside * 1.3);
  } finally {
    await proxy.stop();
  }
});
