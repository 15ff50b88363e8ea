import { writeFileSync } from 'node:fs';
import { expect, test, waitForReady } from '../support/fixtures.js';
import { brightness, renderScene, type SceneImage, scenePng, world } from '../support/sdf-scenes.js';

// Finite-height occluders: a light 60 units up at x = 40 (y = 100), an occluder of radius 10 at
// x = 100. For a pixel at x on the axis the ray enters the occluder at x = 110 with height
// 60 · (x − 110) / (x − 40): below a 20-high top (stopped) up to x = 145, above it beyond.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

function mean(image: SceneImage, x: number, y: number): number {
  let sum = 0;
  for (let dy = -1; dy <= 1; dy++)
    for (let dx = -1; dx <= 1; dx++) sum += brightness(world(image, x + dx, y + dy));
  return sum / 9;
}

// Where the low occluder's shadow has ended for each light, and a point well inside it.
const cases = [
  // Point light: the end at x = 145 (analytic), fully stopped until ~138.
  { light: 'point', behind: 118, beyond: 158 },
  // Line light (60 long, at x = 40): rays to its nearest point, so the same end on the axis.
  { light: 'line', behind: 118, beyond: 158 },
  // Sun with slope 1: a 20-high occluder's shadow ends 20 behind it (x = 130); a tall one runs
  // the whole 60-unit trace (x = 170).
  { light: 'sun', behind: 116, beyond: 150 },
];

for (const { light, behind, beyond } of cases) {
  test(`${light} light: a low occluder's shadow ends, a default-height one does not`, async ({
    page,
  }, testInfo) => {
    const low = await renderScene(page, `height-${light}-low`);
    const tall = await renderScene(page, `height-${light}-tall`);
    const alone = await renderScene(page, `height-${light}-alone`);
    writeFileSync(testInfo.outputPath(`${light}-low.png`), scenePng(low, 3));
    writeFileSync(testInfo.outputPath(`${light}-tall.png`), scenePng(tall, 3));
    // Just behind the occluder both shadow alike.
    expect(mean(low, behind, 100)).toBeLessThan(mean(alone, behind, 100) - 20);
    expect(Math.abs(mean(low, behind, 100) - mean(tall, behind, 100))).toBeLessThan(6);
    // Beyond the end: the low one's shadow is gone, the tall one's is still there.
    expect(Math.abs(mean(low, beyond, 100) - mean(alone, beyond, 100))).toBeLessThan(5);
    expect(mean(tall, beyond, 100)).toBeLessThan(mean(alone, beyond, 100) - 8);
  });
}

test('the shadow ends where the geometry says (point light, both occluder rules)', async ({ page }) => {
  const alone = await renderScene(page, 'height-point-alone');
  for (const name of ['height-point-low', 'height-point-low-nearest']) {
    const low = await renderScene(page, name);
    const shade = (x: number) => mean(alone, x, 100) - mean(low, x, 100);
    // Shadowed up to ~138 (rays below 90 % of the top), lit from the analytic end at 145 on.
    expect(shade(132)).toBeGreaterThan(15);
    expect(Math.abs(shade(147))).toBeLessThan(5);
  }
});

test('8-bit fallback: the height survives the companded relief attachment', async ({ page }) => {
  const low = await renderScene(page, 'height-point-low', { withoutFloatTargets: true });
  const alone = await renderScene(page, 'height-point-alone', { withoutFloatTargets: true });
  expect(low.stats.fieldEncoding).toBe('byte');
  expect(mean(low, 118, 100)).toBeLessThan(mean(alone, 118, 100) - 20);
  expect(Math.abs(mean(low, 158, 100) - mean(alone, 158, 100))).toBeLessThan(5);
});

test("a light in the plane (height 0) keeps even a low occluder's shadow endless", async ({ page }) => {
  const ground = await renderScene(page, 'height-point-low-ground-light');
  const tall = await renderScene(page, 'height-point-tall');
  for (const x of [118, 158, 200])
    expect(Math.abs(mean(ground, x, 100) - mean(tall, x, 100))).toBeLessThan(3);
});
