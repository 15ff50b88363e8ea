import { expect, test, waitForReady } from '../support/fixtures.js';
import { type GiImage, linearAt, renderGi, rgbAt, saveGi } from '../support/gi.js';

// Radiance cascades light the scene from emissive shapes: lit faces, shadows, no leaks, linearity.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-gi/'));
  await waitForReady(page);
});

const luminance = ([r, g, b]: number[]) => 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;

test('an emitter lights the wall facing it and not the far side of an occluder', async ({ page }, info) => {
  const image = await renderGi(page, 'occluder');
  await saveGi(info, 'occluder', image);
  expect(image.stats.giCascades).toBeGreaterThanOrEqual(3);
  const before = luminance(rgbAt(image, 70, 50)); // floor between emitter and bar
  const behind = luminance(rgbAt(image, 100, 50)); // floor in the bar's shadow
  const litFace = luminance(rgbAt(image, 82, 50)); // inside the bar, at its face toward the emitter
  const farFace = luminance(rgbAt(image, 88, 50)); // inside the bar, its far face
  expect(before).toBeGreaterThan(60);
  expect(behind).toBeLessThan(before * 0.25);
  expect(litFace).toBeGreaterThan(farFace + 30);
  // The emitter itself glows.
  expect(luminance(rgbAt(image, 25, 50))).toBeGreaterThan(200);
});

test('doubling emission intensity doubles the received linear radiance within 5 %', async ({ page }) => {
  const one = await renderGi(page, 'occluder', { linear: true, intensity: 1 });
  const two = await renderGi(page, 'occluder', { linear: true, intensity: 2 });
  for (const [x, y] of [
    [50, 50],
    [70, 30],
    [60, 80],
    [40, 90],
  ] as const) {
    const a = luminance(linearAt(one, x, y));
    const b = luminance(linearAt(two, x, y));
    expect(a, `lit at ${x},${y}`).toBeGreaterThan(0.005);
    expect(b / a, `ratio at ${x},${y}`).toBeGreaterThan(1.9);
    expect(b / a, `ratio at ${x},${y}`).toBeLessThan(2.1);
  }
});

test('a closed room stays dark with a bright emitter outside, and a scene without emitters is black', async ({
  page,
}, info) => {
  const room = await renderGi(page, 'room');
  await saveGi(info, 'room', room);
  // Outside the room it is bright; every pixel inside (away from the wall faces) stays black.
  expect(luminance(rgbAt(room, 50, 50))).toBeGreaterThan(80);
  let brightest = 0;
  for (let y = 24; y <= 76; y += 2)
    for (let x = 76; x <= 124; x += 2) brightest = Math.max(brightest, luminance(rgbAt(room, x, y)));
  expect(brightest).toBeLessThan(3);
  const dark = await renderGi(page, 'dark', { settings: { giBounce: 0.9 }, frames: 4 });
  expect(Math.max(...dark.data.filter((_, i) => i % 4 !== 3))).toBeLessThan(3);
});

test('melted MetaCircles emit like other shapes: their blob glows and lights the scene', async ({
  page,
}, info) => {
  const meta = await renderGi(page, 'meta', { linear: true });
  const dull = await renderGi(page, 'meta', { linear: true, intensity: 0 });
  const disc = await renderGi(page, 'occluder', { linear: true });
  await saveGi(info, 'meta', await renderGi(page, 'meta'));
  const lit = luminance(linearAt(meta, 70, 50));
  // Three r = 5 discs melted together (the smooth union swells them to a blob ~30 units across)
  // against one r = 8 disc: the same order of light, more for the larger emitter.
  const reference = luminance(linearAt(disc, 70, 50));
  expect(lit).toBeGreaterThan(reference);
  expect(lit).toBeLessThan(8 * reference);
  expect(luminance(linearAt(meta, 100, 50))).toBeLessThan(lit * 0.25); // the bar's shadow
  // The blob glows all along, also where its members melt into each other.
  for (const x of [20, 22.5, 25, 27.5, 30])
    expect(luminance(linearAt(meta, x, 50)), `x=${x}`).toBeGreaterThan(0.5);
  // Intensity 0: nothing emits, the scene is black.
  expect(luminance(linearAt(dull, 70, 50))).toBeLessThan(1e-3);
  expect(luminance(linearAt(dull, 25, 50))).toBeLessThan(1e-3);
});

export type { GiImage };
