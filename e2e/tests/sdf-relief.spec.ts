import { writeFileSync } from 'node:fs';
import { expect, test, waitForReady } from '../support/fixtures.js';
import {
  brightness,
  compareImages,
  renderScene,
  type SceneImage,
  scenePng,
  world,
} from '../support/sdf-scenes.js';

// Relief: 2.5D shading from the field. A white disc (r 60, centre (160, 100)) lit from the left.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

const at = (image: SceneImage, x: number, y: number) => brightness(world(image, x, y));
/** Mean brightness over a 5×5 block around (x, y). */
function mean(image: SceneImage, x: number, y: number): number {
  let sum = 0;
  for (let dy = -2; dy <= 2; dy++) for (let dx = -2; dx <= 2; dx++) sum += at(image, x + dx, y + dy);
  return sum / 25;
}

for (const light of ['circle', 'flashlight', 'spot', 'directional', 'line']) {
  test(`dome lit by a ${light} light from the left: left half brighter, far rim dark`, async ({
    page,
  }, testInfo) => {
    const dome = await renderScene(page, `dome-${light}`);
    const flat = await renderScene(page, `flat-${light}`);
    writeFileSync(testInfo.outputPath(`dome-${light}.png`), scenePng(dome, 3));
    // Mirror points 35 units left and right of the centre, and the rims 6 units inside the edge.
    const left = mean(dome, 125, 100);
    const right = mean(dome, 195, 100);
    expect(left).toBeGreaterThan(right + 40);
    // Flat shading only falls off with distance; the dome's contrast is far stronger.
    const flatContrast = mean(flat, 125, 100) / Math.max(1, mean(flat, 195, 100));
    expect(left / Math.max(1, right)).toBeGreaterThan(1.5 * flatContrast);
    // The rim facing away from the light is dark: the ambient alone (0.02 linear ≈ 40 in sRGB),
    // unlike the flat disc.
    expect(mean(dome, 214, 100)).toBeLessThan(46);
    expect(mean(dome, 214, 100)).toBeLessThan(mean(flat, 214, 100) - 25);
    // The centre faces the viewer: N = ẑ, so it is lit as the flat disc is (within dithering).
    expect(Math.abs(mean(dome, 160, 100) - mean(flat, 160, 100))).toBeLessThan(6);
  });
}

test("the light's height sets its elevation: overhead shades the dome almost evenly, low rakes it", async ({
  page,
}, testInfo) => {
  const flat = await renderScene(page, 'flat-circle');
  const dome = await renderScene(page, 'dome-circle'); // height 0: 45°
  const high = await renderScene(page, 'dome-circle-high');
  const low = await renderScene(page, 'dome-circle-low');
  writeFileSync(testInfo.outputPath('dome-high.png'), scenePng(high, 3));
  writeFileSync(testInfo.outputPath('dome-low.png'), scenePng(low, 3));
  const contrast = (image: SceneImage) => mean(image, 125, 100) / Math.max(1, mean(image, 195, 100));
  // Nearly overhead (cot 0.09–0.16): the slope term almost vanishes, close to the flat contrast.
  expect(contrast(high)).toBeGreaterThan(contrast(flat));
  expect(contrast(high)).toBeLessThan(1.25 * contrast(flat));
  expect(contrast(dome)).toBeGreaterThan(1.5 * contrast(high));
  // Low (cot ≥ 4): the slope facing the light is far brighter than at 45°, the far slope dark.
  expect(mean(low, 125, 100)).toBeGreaterThan(mean(dome, 125, 100) + 15);
  expect(mean(low, 195, 100)).toBeLessThan(46);
  // The centre faces up: N·L / ẑ·L = 1 at any elevation.
  expect(Math.abs(mean(high, 160, 100) - mean(flat, 160, 100))).toBeLessThan(6);
});

test('8-bit fallback: the dome is shaded the same way', async ({ page }) => {
  const dome = await renderScene(page, 'dome-circle', { withoutFloatTargets: true });
  const float = await renderScene(page, 'dome-circle');
  expect(dome.stats.fieldEncoding).toBe('byte');
  expect(mean(dome, 125, 100)).toBeGreaterThan(mean(dome, 195, 100) + 40);
  for (const [x, y] of [
    [125, 100],
    [195, 100],
    [160, 140],
    [160, 100],
  ] as const)
    expect(Math.abs(mean(dome, x, y) - mean(float, x, y))).toBeLessThan(10);
});

test("relief 'none' keeps the flat look, also while relief shading is on for another shape", async ({
  page,
}) => {
  const beside = await renderScene(page, 'flat-circle-beside-dome');
  const alone = await renderScene(page, 'flat-circle-alone');
  // Only the small shape at (290, 30) differs; crop it away by comparing the left 250 columns.
  const crop = (i: SceneImage): SceneImage => ({
    ...i,
    data: i.data.map((v, k) => (Math.floor(k / 4) % i.width < 250 ? v : 0)),
  });
  expect(compareImages(crop(beside), crop(alone), 1).share).toBe(0);
  // And the domed one is shaded: it differs from the flat one.
  expect(Math.abs(mean(beside, 300, 30) - mean(alone, 300, 30))).toBeGreaterThan(5);
});

test('bevel: flat top shaded like none, the edge band shaded by its slope', async ({ page }, testInfo) => {
  const bevel = await renderScene(page, 'bevel');
  const flat = await renderScene(page, 'bevelFlat');
  writeFileSync(testInfo.outputPath('bevel.png'), scenePng(bevel, 3));
  // The box spans x 90–230, y 50–150; the bevel is 14 wide. Top: as flat.
  for (const x of [120, 160, 200]) expect(Math.abs(mean(bevel, x, 100) - mean(flat, x, 100))).toBeLessThan(4);
  // Left band faces the light: at least as bright as flat; right band faces away: darker.
  expect(mean(bevel, 96, 100)).toBeGreaterThan(mean(flat, 96, 100) + 5);
  expect(mean(bevel, 225, 100)).toBeLessThan(mean(flat, 225, 100) - 15);
  // Top and bottom bands face sideways to a light on the left: between the two.
  expect(mean(bevel, 160, 145)).toBeLessThan(mean(bevel, 96, 100));
});

test('hemisphere ambient follows the relief normal: sky above the middle, ground below', async ({ page }) => {
  const image = await renderScene(page, 'dome-hemisphere');
  // 30 units above/below the centre, deeper than the field clamp: the plain field gradient gives
  // only the mean there, the dome's normal still tilts up (blue) or down (red).
  const [tr, , tb] = world(image, 160, 130);
  const [br, , bb] = world(image, 160, 70);
  expect(tb).toBeGreaterThan(tr + 60);
  expect(br).toBeGreaterThan(bb + 60);
});

test('smooth unions blend their relief: meta circles shade as one lump', async ({ page }) => {
  const image = await renderScene(page, 'dome-meta');
  expect(mean(image, 105, 100)).toBeGreaterThan(mean(image, 230, 100) + 40);
});
