import { expect, test, waitForReady } from '../support/fixtures.js';
import { colorDistance, pixelAt, readPixels } from '../support/pixels.js';

test('three.js renders in WebGL2 and pixels read back', async ({ page, preview }) => {
  await page.goto(preview.url('three-basic/'));
  await waitForReady(page);
  const info = await page.evaluate(
    () => (window as unknown as { __info: { webgl2: boolean; renderer: string } }).__info,
  );
  expect(info.webgl2).toBe(true);
  expect(info.renderer.toLowerCase()).toContain('swiftshader');

  const pixels = await readPixels(page, 'canvas');
  expect([pixels.width, pixels.height]).toEqual([320, 200]);
  expect(colorDistance(pixelAt(pixels, 40, 100), [255, 0, 0])).toBeLessThan(3);
  expect(colorDistance(pixelAt(pixels, 240, 100), [0, 255, 0])).toBeLessThan(3);
  expect(colorDistance(pixelAt(pixels, 300, 20), [0, 0, 255])).toBeLessThan(3);
  await expect(page.locator('canvas')).toHaveScreenshot('three-basic.png');
});

test.describe('console guard', () => {
  test.use({ allowedConsoleErrors: [/^expected harness error$/] });
  test('allow-listed console errors do not fail a test', async ({ page, preview, consoleGuard }) => {
    await page.goto(preview.url('three-basic/'));
    await page.evaluate(() => console.error('expected harness error'));
    await page.evaluate(() => console.error('surprise harness failure'));
    // The guard saw exactly the unexpected one; empty it so this test itself passes.
    await expect.poll(() => consoleGuard.length).toBe(1);
    expect(consoleGuard[0]).toContain('surprise harness failure');
    consoleGuard.length = 0;
  });
});
