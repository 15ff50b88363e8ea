import { expect, test, waitForReady } from '../support/fixtures.js';
import { brightness, renderScene, world } from '../support/sdf-scenes.js';

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

test('circle light falls off with distance and a circle casts a shadow', async ({ page }) => {
  const image = await renderScene(page, 'circleLight');
  // Light at (60, 100); circle r 20 at (160, 100). Points 130 units from the light:
  const shadowed = brightness(world(image, 190, 100));
  const open = brightness(world(image, 60 + 92, 100 + 92));
  expect(open).toBeGreaterThan(shadowed + 25);
  // Near the light is brighter than far from it.
  expect(brightness(world(image, 70, 100))).toBeGreaterThan(open + 20);
  // Light penetrates the object (its lit side is not black).
  expect(world(image, 143, 100)[0]).toBeGreaterThan(60);
});

test('secondShadows: false — an object already in shadow casts no second shadow', async ({ page }) => {
  const settings = { secondShadows: false };
  const both = await renderScene(page, 'shadowInShadow', { settings });
  const onlyA = await renderScene(page, 'shadowInShadowWithoutB', { settings });
  const sdf2dLike = await renderScene(page, 'shadowInShadow');
  const behindB = (image: typeof both) => brightness(world(image, 240, 100));
  // Behind B, inside A's shadow: as bright as without B.
  for (const x of [225, 240, 260, 290]) {
    for (const y of [96, 100, 104]) {
      const difference = Math.abs(brightness(world(both, x, y)) - brightness(world(onlyA, x, y)));
      expect(difference, `${x},${y}`).toBeLessThan(6);
    }
  }
  // The default keeps sdf-2d's look, where B darkens its part of A's shadow.
  expect(behindB(sdf2dLike)).toBeLessThan(behindB(onlyA) - 6);
  // A's shadow is real: right behind A it is much darker than the open at the same distance.
  expect(brightness(world(onlyA, 125, 100))).toBeLessThan(brightness(world(onlyA, 100, 160)) - 30);
});

test('flashlight lights a cone along its direction only', async ({ page }) => {
  const image = await renderScene(page, 'flashlight');
  const ahead = brightness(world(image, 140, 100));
  expect(ahead).toBeGreaterThan(120);
  expect(brightness(world(image, 10, 100))).toBeLessThan(ahead / 3);
  expect(brightness(world(image, 60, 190))).toBeLessThan(ahead / 3);
});

test('user-defined light type (disc light) shades through the same pipeline', async ({ page }) => {
  const image = await renderScene(page, 'discLight');
  const [r, g, b] = world(image, 160, 100);
  expect(g).toBeGreaterThan(180);
  expect(Math.max(r, b)).toBeLessThan(40);
  expect(brightness(world(image, 160, 170))).toBeLessThan(20);
});

test('dithering breaks 8-bit bands without shifting brightness', async ({ page }) => {
  const changes = (image: { data: number[]; width: number }) => {
    let n = 0;
    let sum = 0;
    const row = 100 * image.width * 4;
    for (let x = 100; x < 300; x++) {
      const a = image.data[row + x * 4]!;
      sum += a;
      if (a !== image.data[row + (x + 1) * 4]) n++;
    }
    return { n, mean: sum / 200 };
  };
  const banded = changes(await renderScene(page, 'gradient', { settings: { dithering: false } }));
  const dithered = changes(await renderScene(page, 'gradient', { settings: { dithering: true } }));
  // Without dithering the slow falloff shows as runs of equal values (bands).
  expect(banded.n).toBeLessThan(80);
  expect(dithered.n).toBeGreaterThan(banded.n * 1.5);
  expect(Math.abs(dithered.mean - banded.mean)).toBeLessThan(1.5);
});

test('lights far outside the view are culled, and fade near the cut-off', async ({ page }) => {
  // The light sits 60 units left of the view.
  const full = await renderScene(page, 'gradient', { settings: { lightCutoffDistance: 1000 } });
  const fading = await renderScene(page, 'gradient', { settings: { lightCutoffDistance: 80 } });
  const culled = await renderScene(page, 'gradient', { settings: { lightCutoffDistance: 50 } });
  expect(full.stats.lightsDrawn).toBe(1);
  expect(fading.stats.lightsDrawn).toBe(1);
  expect(culled.stats.lightsCulled).toBe(1);
  const at = (image: typeof full) => brightness(world(image, 20, 100));
  expect(at(full)).toBeGreaterThan(at(fading) + 15);
  expect(at(fading)).toBeGreaterThan(at(culled) + 15);
});
