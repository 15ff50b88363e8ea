import { expect, test, waitForReady } from '../support/docs-server.js';
import { distinctColors, fractionNear, readPixels } from '../support/pixels.js';

// Every live demo draws a non-blank canvas. Small canvases: SwiftShader needs ~0.2–2 s a frame.
const DEMOS = [
  'tunnel',
  'metaballs',
  'rain',
  'blob',
  'thousands',
  'many-lights',
  'thousand-lights',
  'neon',
  'custom-light',
  'react',
];
const SIZE = '?w=240&h=150';

test('the demo list here matches the site navigation (a new demo cannot go untested)', async ({
  page,
  docs,
}) => {
  await page.goto(docs.url(''));
  await waitForReady(page);
  const linked = await page
    .locator('nav a[href^="#/demo/"]')
    .evaluateAll((as) => as.map((a) => a.getAttribute('href')?.replace('#/demo/', '')));
  expect(linked.sort()).toEqual([...DEMOS].sort());
});

for (const id of DEMOS) {
  test(`demo ${id} draws a non-blank canvas beside its source`, async ({ page, docs }) => {
    // Heavy scenes (64 shadowed lights, 5000 shapes) take seconds per frame on a busy SwiftShader.
    test.slow();
    await page.goto(docs.url(`${SIZE}#/demo/${id}`));
    await waitForReady(page, 150_000);
    const canvas = page.locator('.demo-stage canvas');
    await expect(canvas).toHaveCount(1);
    const pixels = await readPixels(canvas);
    // Element screenshots may take one extra row or column at a fractional layout offset.
    expect(Math.abs(pixels.width - 240) + Math.abs(pixels.height - 150)).toBeLessThanOrEqual(2);
    // Blank = one flat colour; a lit SDF scene has gradients, shapes and shadows.
    expect(distinctColors(pixels), 'distinct colours').toBeGreaterThan(40);
    expect(fractionNear(pixels, [0, 0, 0], 8), 'black share').toBeLessThan(0.5);
    expect(fractionNear(pixels, [255, 255, 255], 8), 'white share').toBeLessThan(0.5);
    // The source panel shows the very file that runs (imported with ?raw).
    await expect(page.locator('.code code')).toContainText('export default function');
    await page.screenshot({ path: test.info().outputPath(`${id}.png`) });
  });
}
