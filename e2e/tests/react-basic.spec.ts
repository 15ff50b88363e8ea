import type { Page } from '@playwright/test';
import { expect, test, waitForReady } from '../support/fixtures.js';
import { colorDistance, meanDifference, pixelAt, readPixels } from '../support/pixels.js';

// The page (e2e/pages/react-basic) renders three canvases side by side; see its main.tsx.
test.use({ viewport: { width: 1300, height: 220 } });

interface PageState {
  created: Record<string, number>;
  frames: Record<string, number>;
  ready: Record<string, boolean>;
}

const state = (page: Page) => page.evaluate(() => (window as unknown as { __page: PageState }).__page);
const memory = (page: Page) =>
  page.evaluate(() =>
    (window as unknown as { __page: { memory: () => Record<string, number> } }).__page.memory(),
  );
const control = (page: Page, name: string, value: unknown) =>
  page.evaluate(
    ([n, v]) => (window as unknown as { __controls: Record<string, (x: unknown) => void> }).__controls[n]!(v),
    [name, value] as const,
  );

/** Runs `action` and waits until the named canvas drew at least one more SDF frame. */
async function redrawn(page: Page, name: string, action: () => Promise<unknown>) {
  const before = (await state(page)).frames[name] ?? 0;
  await action();
  await expect
    .poll(async () => (await state(page)).frames[name] ?? 0, { timeout: 20_000 })
    .toBeGreaterThan(before);
  // The compositor shows the frame after the next animation frame.
  await page.evaluate(
    () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))),
  );
}

test('standalone <SdfScene frameloop="demand"> draws, and prop changes redraw it', async ({
  page,
  preview,
}) => {
  await page.goto(preview.url('react-basic/'));
  await waitForReady(page);
  const canvas = page.locator('#demand canvas');
  const before = await readPixels(canvas);
  expect([before.width, before.height]).toEqual([320, 200]);
  const center = pixelAt(before, 160, 100);
  const ring = pixelAt(before, 160 + 55, 100); // outside the radius-40 circle
  const floor = pixelAt(before, 300, 190);
  expect(colorDistance(center, floor)).toBeGreaterThan(40);
  expect(center[0]).toBeGreaterThan(center[1] + 20); // the red circle
  await expect(canvas).toHaveScreenshot('react-basic-demand.png');

  // Radius prop: the pixel 55 px from the centre becomes part of the circle.
  await redrawn(page, 'demand', () => control(page, 'setRadius', 70));
  const grown = await readPixels(canvas);
  expect(colorDistance(pixelAt(grown, 160 + 55, 100), ring)).toBeGreaterThan(30);
  expect(pixelAt(grown, 160 + 55, 100)[0]).toBeGreaterThan(pixelAt(grown, 160 + 55, 100)[1] + 10);

  // Colour prop: the circle turns green.
  await redrawn(page, 'demand', () => control(page, 'setColor', '#30e040'));
  const green = pixelAt(await readPixels(canvas), 160, 100);
  expect(green[1]).toBeGreaterThan(green[0] + 20);
  // Nothing else asked for frames: demand mode drew only on these changes.
  const frames = (await state(page)).frames['demand']!;
  await page.waitForTimeout(500);
  expect((await state(page)).frames['demand']).toBe(frames);
});

test('<SdfLayer> inside an ordinary <Canvas> is the background under a mesh, in screen and texture mode', async ({
  page,
  preview,
}) => {
  await page.goto(preview.url('react-basic/'));
  await waitForReady(page);
  const pixels = await readPixels(page.locator('#embedded canvas'));
  expect(colorDistance(pixelAt(pixels, 250, 100), [0, 255, 0])).toBeLessThan(3); // the mesh, on top
  const box = pixelAt(pixels, 100, 100); // the SDF rounded box
  expect(box[2]).toBeGreaterThan(box[0] + 20);
  const floor = pixelAt(pixels, 10, 190); // the SDF background, not the clear colour
  expect(colorDistance(floor, [0, 0, 0])).toBeGreaterThan(40);
  expect(colorDistance(floor, box)).toBeGreaterThan(40);
  await expect(page.locator('#embedded canvas')).toHaveScreenshot('react-basic-embedded.png');

  // mode="texture": r3f renders, the SDF image is scene.background (sRGB target, not tone-mapped).
  const texture = await readPixels(page.locator('#texture canvas'));
  expect(colorDistance(pixelAt(texture, 250, 100), [0, 255, 0])).toBeLessThan(3);
  expect(meanDifference(texture, pixels)).toBeLessThan(2);
});

test('mounting and unmounting a layer under StrictMode leaves renderer.info.memory as before', async ({
  page,
  preview,
}) => {
  await page.goto(preview.url('react-basic/'));
  await waitForReady(page);
  const baseline = await memory(page);
  await control(page, 'setLayer', true);
  await expect
    .poll(async () => (await state(page)).ready['mountable'] === true, { timeout: 30_000 })
    .toBe(true);
  const mounted = await memory(page);
  expect(mounted['textures']).toBeGreaterThan(baseline['textures']!);
  expect(mounted['programs']).toBeGreaterThan(baseline['programs']!);
  const lit = pixelAt(await readPixels(page.locator('#mountable canvas')), 160, 100);
  expect(colorDistance(lit, [0, 0, 0])).toBeGreaterThan(40);

  await control(page, 'setLayer', false);
  await expect.poll(() => memory(page), { timeout: 10_000 }).toEqual(baseline);
  // Again, to catch a leak that only shows on the second mount.
  await control(page, 'setLayer', true);
  await expect
    .poll(async () => (await memory(page))['textures'], { timeout: 30_000 })
    .toBeGreaterThan(baseline['textures']!);
  await control(page, 'setLayer', false);
  await expect.poll(() => memory(page), { timeout: 10_000 }).toEqual(baseline);
  expect((await state(page)).created['mountable']).toBeGreaterThanOrEqual(2);
});
