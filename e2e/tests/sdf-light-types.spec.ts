import { writeFileSync } from 'node:fs';
import { expect, test, waitForReady } from '../support/fixtures.js';
import { brightness, renderScene, scenePng, world } from '../support/sdf-scenes.js';

// SpotLight, DirectionalLight, LineLight and castShadows: lit where expected, shadowed behind an occluder.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

test('SpotLight lights its cone, softens its edge, and a circle shadows it', async ({ page }, testInfo) => {
  const image = await renderScene(page, 'spotLight');
  const alone = await renderScene(page, 'spotLightAlone');
  writeFileSync(testInfo.outputPath('spot.png'), scenePng(image, 3));
  const at = (i: typeof image, x: number, y: number) => brightness(world(i, x, y));
  // Ahead in the cone: lit; outside the cone (45° off axis): dark.
  expect(at(image, 120, 100)).toBeGreaterThan(100);
  expect(at(image, 120, 180)).toBeLessThan(8);
  // Behind the circle: shadowed; beside the shadow inside the cone: lit.
  expect(at(image, 230, 100)).toBeLessThan(at(alone, 230, 100) - 15);
  expect(at(image, 230, 135)).toBeGreaterThan(at(alone, 230, 135) - 6);
  // The penumbra: the cone's edge is a ramp, not a step.
  const edge = [150, 155, 160, 165].map((y) => at(alone, 190, y));
  expect(edge[0]!).toBeGreaterThan(edge[3]! + 20);
  expect(edge[1]!).toBeLessThan(edge[0]!);
  expect(edge[2]!).toBeGreaterThan(edge[3]!);
});

test('castShadows: false — the light passes the occluder', async ({ page }) => {
  const unshadowed = await renderScene(page, 'spotLightUnshadowed');
  const alone = await renderScene(page, 'spotLightAlone');
  expect(Math.abs(brightness(world(unshadowed, 230, 100)) - brightness(world(alone, 230, 100)))).toBeLessThan(
    4,
  );
});

test('DirectionalLight lights everywhere; shadows reach shadowDistance and no farther', async ({
  page,
}, testInfo) => {
  const image = await renderScene(page, 'directionalLight');
  writeFileSync(testInfo.outputPath('directional.png'), scenePng(image, 3));
  const at = (x: number, y: number) => brightness(world(image, x, y));
  const open = at(40, 40);
  expect(open).toBeGreaterThan(150);
  expect(Math.abs(at(300, 180) - open)).toBeLessThan(6);
  // Just behind the circle (x 120–160): shadowed. 100 units behind, beyond the 60-unit trace: lit.
  expect(at(135, 100)).toBeLessThan(open - 25);
  expect(at(230, 100)).toBeGreaterThan(open - 6);
  // Beside the shadow: lit.
  expect(at(135, 150)).toBeGreaterThan(open - 6);
});

test('LineLight glows along its length and a circle casts a soft shadow from the whole tube', async ({
  page,
}, testInfo) => {
  const image = await renderScene(page, 'lineLight');
  const alone = await renderScene(page, 'lineLightAlone');
  writeFileSync(testInfo.outputPath('line.png'), scenePng(image, 3));
  const at = (i: typeof image, x: number, y: number) => brightness(world(i, x, y));
  // Even along the tube, dimmer away from it, dark beyond its ends' reach.
  expect(Math.abs(at(alone, 100, 50) - at(alone, 220, 50))).toBeLessThan(4);
  expect(at(alone, 160, 50)).toBeGreaterThan(at(alone, 160, 150) + 30);
  // Above the circle: darker than without it, but not black (the tube's ends still shine past it).
  const shadowed = at(image, 160, 130);
  expect(shadowed).toBeLessThan(at(alone, 160, 130) - 15);
  expect(shadowed).toBeGreaterThan(0.25 * at(alone, 160, 130));
  // Far to the side the circle hides nothing.
  expect(Math.abs(at(image, 70, 130) - at(alone, 70, 130))).toBeLessThan(4);
});

test('hemisphere ambient: sky colour on top of a shape, ground colour below; off is flat', async ({
  page,
}, testInfo) => {
  const image = await renderScene(page, 'hemisphere');
  const flat = await renderScene(page, 'flatAmbient');
  writeFileSync(testInfo.outputPath('hemisphere.png'), scenePng(image, 3));
  // 4 units inside the rim: the normal fades toward the mean deeper in (the field is clamped).
  const [tr, , tb] = world(image, 160, 156);
  const [br, , bb] = world(image, 160, 44);
  expect(tb).toBeGreaterThan(tr + 100);
  expect(br).toBeGreaterThan(bb + 100);
  // Left and right edges face sideways: an even mix.
  const [sr, , sb] = world(image, 104, 100);
  expect(Math.abs(sr - sb)).toBeLessThan(40);
  // Deep inside: the mean of sky and ground.
  const [cr, , cb] = world(image, 160, 100);
  expect(Math.abs(cr - cb)).toBeLessThan(20);
  // Off: sdf-2d's flat ambient, top equals bottom.
  expect(brightness(world(flat, 160, 150))).toBeCloseTo(brightness(world(flat, 160, 50)), 0);
});
