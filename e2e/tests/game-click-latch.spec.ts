import type { Page } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { openLobby, quickPlay } from '../support/game-helpers.js';

// Quick presses on a slow page: every animation frame is held back to 150 ms after the one before
// (a GC pause, a phone under thermal limits), and each press lasts 20 ms, so most presses begin and
// end between two frames. Every one must still fire: presses are latched (controls/press-latch.ts).

const FRAME_MS = 150;
const PRESS_MS = 20;
const PRESSES = 20;
/**
 * Least time between presses: longer than the shot interval (150 ms) and enough for energy to come
 * back. On a loaded machine frames run slower than FRAME_MS; the gap then grows to 2.5 frames so
 * that each frame still sees at most one press (what is tested is a press lost inside one frame).
 */
const GAP_MS = 400;

async function slowFrames(page: Page): Promise<void> {
  await page.addInitScript((frameMs) => {
    const native = window.requestAnimationFrame.bind(window);
    let last = 0;
    window.requestAnimationFrame = (callback) =>
      window.setTimeout(
        () =>
          native((time) => {
            last = performance.now();
            callback(time);
          }),
        Math.max(0, last + frameMs - performance.now()),
      );
    window.cancelAnimationFrame = (id) => window.clearTimeout(id);
  }, FRAME_MS);
}

function predicted(page: Page) {
  return page.evaluate(() =>
    (
      window as unknown as {
        __game: { predictedShots(): { inFlight: number; matched: number; refused: number } };
      }
    ).__game.predictedShots(),
  );
}

function medianFrameMs(page: Page) {
  return page.evaluate(() => {
    const times = (
      window as unknown as { __game: { stats: { frameTimes: number[] } } }
    ).__game.stats.frameTimes
      .slice(-20)
      .sort((a, b) => a - b);
    return times[Math.floor(times.length / 2)] ?? 0;
  });
}

/**
 * Presses 20 times and waits for the server's answers. Returns the shots the client predicted
 * (drawn in the press's frame), the ones the server matched, and those it dropped as refused.
 */
async function pressAll(page: Page, press: () => Promise<void>) {
  const before = await predicted(page);
  for (let i = 0; i < PRESSES; i++) {
    await press();
    await page.waitForTimeout(Math.max(GAP_MS, 2.5 * (await medianFrameMs(page))));
  }
  await expect.poll(async () => (await predicted(page)).inFlight, { timeout: 10_000 }).toBe(0);
  const after = await predicted(page);
  const matched = after.matched - before.matched;
  const refused = after.refused - before.refused;
  return { predicted: matched + refused, matched, refused };
}

test.use({ gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'] });

test.describe('desktop', () => {
  test.use({ viewport: { width: 800, height: 600 } });

  test('20 clicks of 20 ms at 150 ms frames fire 20 shots', async ({ page, gameServer }) => {
    test.setTimeout(120_000);
    await slowFrames(page);
    await openLobby(page, gameServer, 'Clicker');
    await quickPlay(page);
    expect(await medianFrameMs(page)).toBeGreaterThanOrEqual(FRAME_MS - 5);
    await page.mouse.move(400, 100);
    const shots = await pressAll(page, async () => {
      await page.mouse.down();
      await page.waitForTimeout(PRESS_MS);
      await page.mouse.up();
    });
    console.log(`desktop: ${JSON.stringify(shots)} of ${PRESSES} clicks`);
    expect(await medianFrameMs(page)).toBeGreaterThanOrEqual(FRAME_MS - 5);
    expect(shots.predicted).toBe(PRESSES);
    expect(shots.matched).toBe(PRESSES);
  });
});

test.describe('phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('20 taps of 20 ms at 150 ms frames fire 20 shots', async ({ page, gameServer }) => {
    test.setTimeout(120_000);
    await slowFrames(page);
    await openLobby(page, gameServer, 'Tapper');
    await quickPlay(page);
    const cdp = await page.context().newCDPSession(page);
    const shots = await pressAll(page, async () => {
      await cdp.send('Input.dispatchTouchEvent', {
        type: 'touchStart',
        touchPoints: [{ x: 200, y: 250, id: 1 }],
      });
      await page.waitForTimeout(PRESS_MS);
      await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    });
    console.log(`phone: ${JSON.stringify(shots)} of ${PRESSES} taps`);
    expect(await medianFrameMs(page)).toBeGreaterThanOrEqual(FRAME_MS - 5);
    expect(shots.predicted).toBe(PRESSES);
    expect(shots.matched).toBe(PRESSES);
  });
});
