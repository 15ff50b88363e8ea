import { writeFileSync } from 'node:fs';
import { expect, test, waitForReady } from '../support/fixtures.js';
import { brightness, compareImages, renderScene, scenePng, world } from '../support/sdf-scenes.js';

// Lights live in a float data texture and each light-pass tile loops over the lights that reach it.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

test('4,096 lights of two types: binned per tile equals every light everywhere (within 1 level)', async ({
  page,
}, testInfo) => {
  // The reference evaluates 4,096 lights at every texel: slow on SwiftShader under load.
  test.setTimeout(240_000);
  const binned = await renderScene(page, 'manyLights');
  // The next frames' light program has only the two types' branches (compiled in the background).
  const variant = await renderScene(page, 'manyLights', { settle: true });
  const everywhere = await renderScene(page, 'manyLights', { settings: { lightBinning: false } });
  writeFileSync(testInfo.outputPath('many-lights.png'), scenePng(binned, 3));
  // No cap per type: every light in reach is drawn; culled are exactly the 20 out-of-reach ones.
  expect(binned.stats.lightsDrawn).toBe(4096);
  expect(binned.stats.lightsCulled).toBe(20);
  expect(everywhere.stats.lightsDrawn).toBe(4096);
  // Tiles split until short lists: far fewer lights per tile than in the view.
  expect(binned.stats.lightTiles).toBeGreaterThan(64);
  expect(binned.stats.maxLightsPerTile).toBeLessThan(400);
  expect(everywhere.stats.maxLightsPerTile).toBe(4096);
  expect(compareImages(binned, everywhere, 1).share).toBe(0);
  expect(binned.stats.lightProgramTypes).toBeGreaterThan(2);
  expect(variant.stats.lightProgramTypes).toBe(2);
  expect(compareImages(variant, everywhere, 1).share).toBe(0);
  // Lit everywhere, not black: the lattice of lights covers the view.
  expect(brightness(world(binned, 100, 150))).toBeGreaterThan(20);
});

test('a light whose range ends before a point does not reach it; a ranged light fades smoothly', async ({
  page,
}) => {
  const image = await renderScene(page, 'rangedLight');
  // Light at (100, 100), range 80: bright near, fading, dark from 80 on.
  const at = (x: number) => brightness(world(image, x, 100));
  expect(at(110)).toBeGreaterThan(at(140) + 10);
  expect(at(140)).toBeGreaterThan(at(170) + 5);
  expect(at(185)).toBeLessThan(2);
  expect(at(300)).toBeLessThan(2);
});
