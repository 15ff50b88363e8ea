import { expect, test, waitForReady } from '../support/fixtures.js';
import { compareImages, isRed, renderScene, world } from '../support/sdf-scenes.js';

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

test('2,000 circles on screen: every one is drawn (tiled and as one tile)', async ({ page }) => {
  for (const tileMultiplier of [8, 1]) {
    // One tile is never split here: over-full tiles are then drawn in depth-combined chunks.
    const maxTileSplits = tileMultiplier === 1 ? 0 : 2;
    const image = await renderScene(page, 'manyCircles', {
      settings: { distanceScale: 1, tileMultiplier, maxTileSplits },
    });
    expect(image.stats.shapes).toBe(2000);
    const missing: string[] = [];
    for (let j = 0; j < 40; j++) {
      for (let i = 0; i < 50; i++) {
        const x = 4 + i * 6.4;
        const y = 5 + j * 5;
        const [r, g] = world(image, x, y);
        if (!(r > g + 60)) missing.push(`${x},${y}`);
      }
    }
    expect(missing, `tiles ${tileMultiplier}: missing circles`).toEqual([]);
    // Between the dots is background: circles are not smeared into each other.
    expect(isRed(world(image, 7.2, 7.5))).toBe(false);
    if (tileMultiplier === 1) expect(image.stats.chunkedTiles).toBeGreaterThan(0);
    else expect(image.stats.splitTiles + image.stats.chunkedTiles).toBeGreaterThan(0);
  }
});

test('tiled scene matches the single-tile scene (no seams)', async ({ page }) => {
  const tiled = await renderScene(page, 'mixed', { settings: { tileMultiplier: 8 } });
  const single = await renderScene(page, 'mixed', { settings: { tileMultiplier: 1, maxTileSplits: 0 } });
  const odd = await renderScene(page, 'mixed', { settings: { tileMultiplier: 5 } });
  expect(tiled.stats.tiles).toBe(64);
  expect(single.stats.tiles).toBe(1);
  expect(tiled.stats.averageObjectsPerTile).toBeLessThan(single.stats.averageObjectsPerTile);
  for (const other of [single, odd]) {
    const diff = compareImages(tiled, other, 3);
    expect(diff.share).toBeLessThan(0.001);
    expect(diff.max).toBeLessThan(24);
  }
});

test('a scene 1e6 units from the origin renders like the same scene at the origin', async ({ page }) => {
  const origin = await renderScene(page, 'mixed');
  const far = await renderScene(page, 'mixed', { offset: 1e6 });
  const diff = compareImages(origin, far, 3);
  expect(diff.share).toBeLessThan(0.001);
});

test('dispose() returns renderer.info.memory and programs to their previous counts', async ({ page }) => {
  const memory = () =>
    page.evaluate(() => (window as unknown as { sdfTest: { memory(): object } }).sdfTest.memory());
  // The page's own read-back target is allocated by the first render; count from after it.
  await renderScene(page, 'circle');
  const before = await memory();
  await renderScene(page, 'mixed');
  await renderScene(page, 'noisyPolygon');
  expect(await memory()).toEqual(before);
});

test('SdfPass composes with ordinary three.js content in EffectComposer', async ({ page }) => {
  const result = await page.evaluate(() =>
    (window as unknown as { sdfTest: { composer(): Promise<Record<string, number[]>> } }).sdfTest.composer(),
  );
  const [sr, sg, sb] = result['square']!;
  expect(sb).toBeGreaterThan(200);
  expect(Math.max(sr!, sg!)).toBeLessThan(40);
  expect(isRed(result['circle']!)).toBe(true);
});

test('screenshot of the mixed scene', async ({ page }) => {
  await renderScene(page, 'mixed', { show: true });
  await expect(page.locator('canvas')).toHaveScreenshot('sdf-mixed.png', { maxDiffPixelRatio: 0.02 });
});
