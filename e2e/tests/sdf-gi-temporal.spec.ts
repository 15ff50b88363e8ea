import { expect, test, waitForReady } from '../support/fixtures.js';
import { type GiImage, meanDifference, renderGi, rgbAt } from '../support/gi.js';

// Temporal accumulation of the GI light (giTemporal): it damps small changes, leaves no trail
// behind a moved emitter, and restarts when the view moves or the context is lost.

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-gi/'));
  await waitForReady(page);
});

const luminance = ([r, g, b]: number[]) => 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;

/** Largest channel difference of two images of the same size. */
function maxDifference(a: GiImage, b: GiImage): number {
  let worst = 0;
  for (let i = 0; i < a.data.length; i++)
    if (i % 4 !== 3) worst = Math.max(worst, Math.abs(a.data[i]! - b.data[i]!));
  return worst;
}

test('with nothing moving, frames agree within one level with and without temporal accumulation', async ({
  page,
}) => {
  for (const giTemporal of [0, 0.8]) {
    // Each render starts afresh, so frames 30 and 31 of one scene are consecutive frames (bounce
    // light settles over frames, more slowly with temporal accumulation).
    const settings = { giBounce: 0.8, giTemporal };
    const a = await renderGi(page, 'block', { settings, frames: 30 });
    const b = await renderGi(page, 'block', { settings, frames: 31 });
    expect(maxDifference(a, b), `giTemporal ${giTemporal}`).toBeLessThanOrEqual(1);
  }
});

test('temporal accumulation damps a small blink of an emitter', async ({ page }) => {
  // The emitter's intensity alternates between 1 and 1.1 from frame to frame.
  const step = async (giTemporal: number) => {
    const settings = { giTemporal };
    const a = await renderGi(page, 'occluder', { settings, frames: 12, alternate: 1.1 });
    const b = await renderGi(page, 'occluder', { settings, frames: 13, alternate: 1.1 });
    return meanDifference(a, b);
  };
  const plain = await step(0);
  const damped = await step(0.8);
  console.log(`blink: ${plain.toFixed(3)} without, ${damped.toFixed(3)} with temporal 0.8`);
  expect(plain).toBeGreaterThan(0.5);
  expect(damped).toBeLessThan(plain * 0.4);
});

test('a moved emitter leaves no trail: within 3 frames the image is the one without history', async ({
  page,
}) => {
  // The occluder scene's emitter (at 25, 50) jumps 30 units up after 10 frames.
  const moved = (giTemporal: number, framesAfter: number) =>
    renderGi(page, 'occluder', {
      settings: { giTemporal: giTemporal },
      frames: 10,
      moveBy: [0, 30],
      framesAfter,
    });
  const fresh = await moved(0, 3);
  const first = await moved(0.9, 1);
  const third = await moved(0.9, 3);
  // Where the emitter was, it is dark at once (a change of more than a quarter is not damped)...
  expect(luminance(rgbAt(first, 25, 50))).toBeLessThan(luminance(rgbAt(fresh, 25, 50)) + 3);
  // ...and after 3 frames the whole image is the one without history.
  const diff = meanDifference(third, fresh);
  console.log(
    `moved: mean ${meanDifference(first, fresh).toFixed(3)} after 1, ${diff.toFixed(3)} after 3 frames`,
  );
  expect(diff).toBeLessThan(0.5);
  expect(maxDifference(third, fresh)).toBeLessThan(12);
});

test('a moved view, a resize and a lost context restart the history', async ({ page }) => {
  const settings = { giTemporal: 0.9 };
  // One frame after the view moved: the same image as without temporal accumulation.
  const panned = await renderGi(page, 'occluder', { settings, frames: 8, panBy: [6, 4] });
  const plain = await renderGi(page, 'occluder', { settings: { giTemporal: 0 }, frames: 8, panBy: [6, 4] });
  console.log(`pan: mean difference ${meanDifference(panned, plain).toFixed(4)}`);
  expect(meanDifference(panned, plain)).toBeLessThan(0.05);
  const resized = await renderGi(page, 'occluder', { settings, frames: 4, resizeTo: [240, 150] });
  const resizedPlain = await renderGi(page, 'occluder', {
    settings: { giTemporal: 0 },
    frames: 4,
    resizeTo: [240, 150],
  });
  expect(meanDifference(resized, resizedPlain)).toBeLessThan(0.05);
  const restored = await renderGi(page, 'occluder', { settings, frames: 4, loseContext: true });
  expect(restored.restores).toBe(1);
  // The rebuilt pass draws the scene as before (its history targets are new, not stale).
  const still = await renderGi(page, 'occluder', { settings, frames: 4 });
  expect(meanDifference(restored, still)).toBeLessThan(0.5);
});
