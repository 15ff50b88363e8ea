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
          __noise: {
            base: NoiseStats;
            fine: NoiseStats;
            flat: NoiseStats;
            half: NoiseStats;
            seedDifference: number;
          };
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
  // Half-float texels: same distribution, finer steps than 1/255.
  expect(Math.abs(noise.half.mean - 0.5)).toBeLessThan(0.08);
  expect(noise.half.std).toBeGreaterThan(0.08);
  expect(noise.half.min).toBeGreaterThanOrEqual(0);
  expect(noise.half.max).toBeLessThanOrEqual(1);

  const pixels = await readPixels(page);
  expect(distinctColors(pixels, 4)).toBeGreaterThan(30);
  await expect(page.locator('canvas')).toHaveScreenshot('runtime-noise.png');

  // After a lost and restored context the target is rendered again, texel for texel.
  const drift = await page.evaluate(() =>
    (window as unknown as { __loseAndRestore: () => Promise<number> }).__loseAndRestore(),
  );
  expect(drift).toBeLessThan(0.002);
});

test('custom shapes read user textures, and NoisyPolygon uses the GPU noise', async ({ page, preview }) => {
  await page.goto(preview.url('runtime-noise/'));
  await waitForReady(page);
  const s = await page.evaluate(
    () =>
      (
        window as unknown as {
          __shapes: Record<
            'smallDiscArea' | 'bigDiscArea' | 'polygonArea' | 'gpuVersusBuiltIn' | 'gpuVersusOtherSeed',
            number
          >;
        }
      ).__shapes,
  );
  console.info(JSON.stringify(s));
  // The disc radius is 20 + 40 × the texel: the user texture reached the shader.
  expect(s.smallDiscArea).toBeGreaterThan(1257 * 0.9);
  expect(s.smallDiscArea).toBeLessThan(1257 * 1.1);
  expect(s.bigDiscArea).toBeGreaterThan(11310 * 0.9);
  expect(s.bigDiscArea).toBeLessThan(11310 * 1.1);
  // An 80² square whose outline moves by up to ±10: roughly its area, shaped by the noise given.
  expect(s.polygonArea).toBeGreaterThan(6400 * 0.7);
  expect(s.polygonArea).toBeLessThan(6400 * 1.3);
  expect(s.gpuVersusBuiltIn).toBeGreaterThan(50);
  expect(s.gpuVersusOtherSeed).toBeGreaterThan(50);
});
