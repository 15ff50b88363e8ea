import { expect, test } from '../support/fixtures.js';
import { distinctColors, meanDifference, readPixels } from '../support/pixels.js';

// The README's complete example (e2e/pages/react-readme/main.tsx, kept equal to the README by
// libs/react-sdf2d/test/readme.test.ts) runs without console errors, draws a lit scene and animates
// through refs. Prop changes changing pixels are asserted in react-basic.spec.ts.
test('the README example renders a lit scene and animates', async ({ page, preview }) => {
  await page.goto(preview.url('react-readme/'));
  const canvas = page.locator('canvas');
  await expect(canvas).toHaveCount(1);
  // No readiness flag in a README example: wait until the scene has visibly drawn.
  await expect
    .poll(async () => distinctColors(await readPixels(canvas)), { timeout: 30_000 })
    .toBeGreaterThan(20);
  const first = await readPixels(canvas);
  expect([first.width, first.height]).toEqual([480, 320]);
  // The swinging metaball moves every frame (useFrame + ref, no React render).
  await expect
    .poll(async () => meanDifference(first, await readPixels(canvas)), { timeout: 20_000 })
    .toBeGreaterThan(0.2);
});
