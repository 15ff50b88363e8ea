import { expect, test, waitForReady } from '../support/fixtures.js';
import { brightness, compareImages, isRed, renderScene, world } from '../support/sdf-scenes.js';

// Without EXT_color_buffer_float the field and light sums live in companded 8-bit targets.

function meanDifference(a: { data: number[] }, b: { data: number[] }): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i++) if (i % 4 !== 3) sum += Math.abs(a.data[i]! - b.data[i]!);
  return sum / ((a.data.length * 3) / 4);
}

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

test('byte-encoded field and light sums render like the half-float ones', async ({ page }) => {
  for (const name of ['mixed', 'circleLight', 'invertedTunnel', 'gradient']) {
    const float = await renderScene(page, name, { encoding: 'float' });
    const byte = await renderScene(page, name, { encoding: 'byte' });
    expect(float.stats.fieldEncoding).toBe('float');
    expect(byte.stats.fieldEncoding).toBe('byte');
    // Edges may move by a fraction of a pixel (8-bit field); nothing else may change visibly.
    expect(compareImages(float, byte, 6).share, name).toBeLessThan(0.04);
    expect(compareImages(float, byte, 40).share, name).toBeLessThan(0.01);
    expect(meanDifference(float, byte), name).toBeLessThan(1);
  }
});

test('a context without float render targets falls back to bytes by itself and still draws', async ({
  page,
}) => {
  const reference = await renderScene(page, 'circleLight', { encoding: 'float' });
  const fallback = await renderScene(page, 'circleLight', { withoutFloatTargets: true });
  expect(fallback.stats.fieldEncoding).toBe('byte');
  expect(compareImages(reference, fallback, 6).share).toBeLessThan(0.01);
  // Not just "similar": the light, its falloff and the shadow are there.
  const shadowed = brightness(world(fallback, 190, 100));
  const open = brightness(world(fallback, 60 + 92, 100 + 92));
  expect(open).toBeGreaterThan(shadowed + 25);
  const shapes = await renderScene(page, 'circle', { withoutFloatTargets: true });
  expect(isRed(world(shapes, 160, 100))).toBe(true);
  expect(isRed(world(shapes, 210, 100))).toBe(false);
});

test('forcing float on a context without float render targets is a clear error, not a blank image', async ({
  page,
}) => {
  const error = await renderScene(page, 'circle', { withoutFloatTargets: true, encoding: 'float' }).then(
    () => null,
    (e: Error) => e.message,
  );
  expect(error).toContain("fieldEncoding 'float' needs EXT_color_buffer_float");
});
