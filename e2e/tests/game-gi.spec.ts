import type { Locator, Page } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { openLobby, quickPlay } from '../support/game-helpers.js';
import { distinctColors, type Pixels, readPixels } from '../support/pixels.js';

// decla.red's "GI lighting" graphics setting: lamps and projectiles become emitters of
// three-sdf2d's radiance cascades. This seed puts a lamp in the first view (the test checks it).
test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '11', '--score-limit', '100000'],
  viewport: { width: 640, height: 400 },
});

interface Hook {
  __game: {
    stats: { frames: number; giCascades: number };
    frame(): {
      view: { x: number; y: number; width: number; height: number };
      lamps: { x: number; y: number }[];
    } | null;
  };
}

/** Mean brightness ((r + g + b) / 3) of the pixels between radii r0 and r1 around (x, y). */
function ringBrightness(p: Pixels, x: number, y: number, r0: number, r1: number): number {
  let sum = 0;
  let n = 0;
  for (let py = Math.max(0, Math.floor(y - r1)); py <= Math.min(p.height - 1, y + r1); py++)
    for (let px = Math.max(0, Math.floor(x - r1)); px <= Math.min(p.width - 1, x + r1); px++) {
      const d = Math.hypot(px + 0.5 - x, py + 0.5 - y);
      if (d < r0 || d > r1) continue;
      const i = (py * p.width + px) * 4;
      sum += (p.data[i]! + p.data[i + 1]! + p.data[i + 2]!) / 3;
      n++;
    }
  return n > 0 ? sum / n : 0;
}

const meanBrightness = (p: Pixels) =>
  ringBrightness(p, p.width / 2, p.height / 2, 0, Math.hypot(p.width, p.height));

/** The lamp nearest the view centre in element pixels, and element pixels per world unit. */
async function lampOnScreen(page: Page, world: Locator) {
  const box = (await world.boundingBox())!;
  const found = await page.evaluate(() => {
    const f = (window as unknown as Hook).__game.frame();
    if (!f) return null;
    const lamp = [...f.lamps].sort(
      (a, b) => Math.hypot(a.x - f.view.x, a.y - f.view.y) - Math.hypot(b.x - f.view.x, b.y - f.view.y),
    )[0];
    return lamp ? { lamp, view: f.view } : null;
  });
  if (!found) return null;
  const { lamp, view } = found;
  // The canvas covers the view (see WorldScene's FrameDriver).
  const k = Math.max(box.width / view.width, box.height / view.height);
  return { x: box.width / 2 + (lamp.x - view.x) * k, y: box.height / 2 - (lamp.y - view.y) * k, k };
}

test('the GI lighting setting makes lamps glow and light their surroundings, never draws a black frame, and is remembered', async ({
  page,
  gameServer,
}) => {
  await openLobby(page, gameServer, 'Ada');
  await quickPlay(page);
  const world = page.getByTestId('world');
  const frames = () => page.evaluate(() => (window as unknown as Hook).__game.stats.frames);
  const cascades = () => page.evaluate(() => (window as unknown as Hook).__game.stats.giCascades);
  expect(await cascades()).toBe(0);
  const direct = await readPixels(world);

  await page.getByRole('button', { name: 'Settings' }).click();
  await page.getByLabel('GI lighting').check();
  await page.getByRole('button', { name: 'Settings' }).click();
  // The renderer rebuilds for GI; the cascades run from then on (not the unavailable fallback).
  await expect.poll(cascades, { timeout: 60_000 }).toBeGreaterThanOrEqual(3);
  expect(JSON.parse((await page.evaluate(() => localStorage.getItem('decla.red/settings'))) ?? '{}').gi).toBe(
    true,
  );

  // Never a black (or blank) frame while the cascades settle.
  const directBrightness = meanBrightness(direct);
  let lit: Pixels = direct;
  for (let i = 0; i < 5; i++) {
    const start = await frames();
    await expect.poll(frames, { timeout: 30_000 }).toBeGreaterThan(start + 1);
    lit = await readPixels(world);
    expect(meanBrightness(lit)).toBeGreaterThan(0.6 * directBrightness);
    expect(distinctColors(lit)).toBeGreaterThan(20);
  }
  await world.screenshot({ path: test.info().outputPath('gi-on.png') });

  // The lamp is a glowing disc now, and its light falls off around it.
  const lamp = await lampOnScreen(page, world);
  expect(lamp, 'a lamp in view (seed 11)').not.toBeNull();
  const { x, y, k } = lamp!;
  expect(x).toBeGreaterThan(0);
  expect(x).toBeLessThan(direct.width);
  expect(y).toBeGreaterThan(0);
  expect(y).toBeLessThan(direct.height);
  const disc = 32 * k; // the GI lamp disc (2 × LAMP_RADIUS) in element pixels
  const glow = ringBrightness(lit, x, y, 0, 0.6 * disc);
  const near = ringBrightness(lit, x, y, 1.5 * disc, 4 * disc);
  const far = ringBrightness(lit, x, y, 10 * disc, 13 * disc);
  // (The disc and the ring right around it both come close to white: only the disc's gain over
  // the direct image and the fall-off further out are compared. How bright the ring gets depends
  // on the autoscaler's distance scale at that moment (+7.7 levels in the dimmest of six runs); without
  // the lamp's light both rings are the same background.)
  expect(glow).toBeGreaterThan(ringBrightness(direct, x, y, 0, 0.6 * disc) + 10);
  expect(near).toBeGreaterThan(far + 4);

  // Off again: direct lighting, and the choice is remembered.
  await page.getByRole('button', { name: 'Settings' }).click();
  await page.getByLabel('GI lighting').uncheck();
  await expect.poll(cascades, { timeout: 60_000 }).toBe(0);
  expect(JSON.parse((await page.evaluate(() => localStorage.getItem('decla.red/settings'))) ?? '{}').gi).toBe(
    false,
  );
});
