import { expect, test, waitForReady } from '../support/fixtures.js';
import { linearAt, meanDifference, renderGi, rgbAt, saveGi } from '../support/gi.js';

// GI over frames and GPU lifetimes: bounce light, context loss, resize, and the 8-bit fallback.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-gi/'));
  await waitForReady(page);
});

const luminance = ([r, g, b]: number[]) => 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;

test('bounce 0 equals the cascades’ direct result; bounce adds light that lit surfaces reflect', async ({
  page,
}, info) => {
  const first = await renderGi(page, 'bounce', { settings: { giBounce: 0.8 }, frames: 1 });
  const still = await renderGi(page, 'bounce', { settings: { giBounce: 0 }, frames: 6 });
  const bounced = await renderGi(page, 'bounce', { settings: { giBounce: 0.8 }, frames: 6 });
  await saveGi(info, 'bounce-0', still);
  await saveGi(info, 'bounce-0.8', bounced);
  // The first frame has no previous light to reflect: it is the direct result, and bounce 0 stays it.
  expect(meanDifference(first, still)).toBeLessThan(0.05);
  // With bounce, the floor in front of the lit wall gets brighter (light from the wall's face)...
  const nearWall = luminance(rgbAt(bounced, 96, 70));
  expect(nearWall).toBeGreaterThan(luminance(rgbAt(still, 96, 70)) + 4);
  // ...and the image settles instead of flickering: two more frames change nearly nothing.
  const settled = await renderGi(page, 'bounce', { settings: { giBounce: 0.8 }, frames: 8 });
  expect(meanDifference(bounced, settled)).toBeLessThan(1);
});

test('a lost and restored context rebuilds the cascades and draws the same image', async ({ page }) => {
  const before = await renderGi(page, 'occluder');
  const after = await renderGi(page, 'occluder', { loseContext: true });
  expect(after.restores).toBe(1);
  expect(after.stats.giCascades).toBeGreaterThan(0);
  expect(meanDifference(before, after)).toBeLessThan(0.5);
  expect(luminance(rgbAt(after, 70, 50))).toBeGreaterThan(60);
});

test('a resize rebuilds the cascade targets for the new size', async ({ page }, info) => {
  const small = await renderGi(page, 'occluder');
  const large = await renderGi(page, 'occluder', { resizeTo: [320, 200] });
  await saveGi(info, 'resized', large, 2);
  expect(large.width).toBe(320);
  expect(large.stats.giProbesX).toBeGreaterThan(small.stats.giProbesX);
  expect(large.stats.giCascades).toBeGreaterThanOrEqual(small.stats.giCascades);
  // Same light at the same world points.
  for (const [x, y] of [
    [70, 50],
    [100, 50],
    [50, 80],
  ] as const) {
    expect(Math.abs(luminance(rgbAt(large, x, y)) - luminance(rgbAt(small, x, y))), `${x},${y}`).toBeLessThan(
      12,
    );
  }
});

test('without float render targets GI is reported unavailable with a warning and direct light is drawn', async ({
  page,
}, info) => {
  const fallback = await renderGi(page, 'lamp', { withoutFloatTargets: true });
  await saveGi(info, 'fallback', fallback);
  expect(fallback.giAvailable).toBe(false);
  expect(fallback.stats.giCascades).toBe(0);
  expect(fallback.warnings.join('\n')).toContain('globalIllumination needs float render targets');
  const direct = await renderGi(page, 'lamp', { settings: { globalIllumination: false } });
  // Never a black frame: the circle light is drawn as without GI.
  expect(luminance(rgbAt(fallback, 60, 60))).toBeGreaterThan(60);
  expect(meanDifference(fallback, direct)).toBeLessThan(1.5);
  // With float targets the same scene adds the emitter's green GI light.
  const gi = await renderGi(page, 'lamp');
  expect(gi.stats.giCascades).toBeGreaterThan(0);
  expect(rgbAt(gi, 30, 30)[1]).toBeGreaterThan(rgbAt(direct, 30, 30)[1] + 20);
});

test('GI works through SdfPass in three’s EffectComposer, like drawing the renderer directly', async ({
  page,
}) => {
  const direct = await renderGi(page, 'occluder', { linear: true, settings: { giBounce: 0.5 }, frames: 3 });
  const composed = await renderGi(page, 'occluder', {
    linear: true,
    composer: true,
    settings: { giBounce: 0.5 },
    frames: 3,
  });
  expect(composed.stats.giCascades).toBeGreaterThanOrEqual(3);
  const lit = luminance(linearAt(composed, 70, 50));
  expect(lit).toBeGreaterThan(0.005);
  expect(luminance(linearAt(composed, 100, 50))).toBeLessThan(lit * 0.25);
  // Same frames, same light: the composer's buffers change nothing (linear values).
  expect(meanDifference(composed, direct)).toBeLessThan(0.002);
});
