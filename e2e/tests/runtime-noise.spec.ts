import { expect, test, waitForReady } from '../support/fixtures.js';
import { distinctColors, readPixels } from '../support/pixels.js';

interface NoiseStats {
  mean: number;
  std: number;
  min: number;
  max: number;
  meanStep: number;
  meanWrapStep: number;
}

test('GPU noise texture has gradient-noise statistics, tiles, and survives context loss', async ({
  page,
  preview,
}) => {
  await page.goto(preview.url('runtime-noise/'));
  await waitForReady(page);
  const noise = await page.evaluate(
    () =>
      (
        window as unknown as {
          __noise: { base: NoiseStats; fine: NoiseStats; flat: NoiseStats; seedDifference: number };
        }
      ).__noise,
  );
  const { base, fine, flat } = noise;
  console.info(JSON.stringify(noise));
  // Centred on 0.5, uses most of the range, never leaves [0, 1].
  expect(base.mean).toBeGreaterThan(0.42);
  expect(base.mean).toBeLessThan(0.58);
  expect(base.std).toBeGreaterThan(0.08);
  expect(base.std).toBeLessThan(0.3);
  expect(base.min).toBeLessThan(0.2);
  expect(base.max).toBeGreaterThan(0.8);
  // Smooth: neighbouring texels differ little (15 cells over 128 texels), and finer noise differs more.
  expect(base.meanStep).toBeLessThan(0.06);
  expect(fine.meanStep).toBeGreaterThan(base.meanStep * 1.8);
  // Tileable: the step across the wrap is an ordinary step.
  expect(base.meanWrapStep).toBeLessThan(base.meanStep * 2.5);
  // Amplitude 0 is the constant mid value; another seed is another pattern.
  expect(flat.std).toBeLessThan(0.003);
  expect(Math.abs(flat.mean - 0.5)).toBeLessThan(0.01);
  expect(noise.seedDifference).toBeGreaterThan(0.05);

  const pixels = await readPixels(page);
  expect(distinctColors(pixels, 4)).toBeGreaterThan(30);
  await expect(page.locator('canvas')).toHaveScreenshot('runtime-noise.png');

  // After a lost and restored context the target is rendered again, texel for texel.
  const drift = await page.evaluate(() =>
    (window as unknown as { __loseAndRestore: () => Promise<number> }).__loseAndRestore(),
  );
  expect(drift).toBeLessThan(0.002);
});
