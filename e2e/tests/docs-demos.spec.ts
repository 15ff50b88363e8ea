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
  'relief',
  'gi-cave',
  'gi-neon-city',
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

// The source panel must never be cut off: at 1280 px it wraps below the canvas (the canvas takes
// 800 px of a ~976 px column), on a wide screen it sits beside it.
for (const { width, beside } of [
  { width: 1280, beside: false },
  { width: 1920, beside: true },
]) {
  test(`at ${width} px the source panel is inside the viewport (${beside ? 'beside' : 'below'} the canvas)`, async ({
    page,
    docs,
  }) => {
    await page.setViewportSize({ width, height: 900 });
    // The page's own stage size (no ?w=): the layout users get. Layout only, no frame awaited.
    await page.goto(docs.url('#/demo/blob'));
    await expect(page.locator('.code code')).toContainText('export default function');
    const panel = (await page.locator('.code').boundingBox())!;
    const pre = (await page.locator('.code pre').boundingBox())!;
    const stage = (await page.locator('.demo-stage').boundingBox())!;
    expect(stage.width).toBe(800);
    for (const box of [panel, pre]) {
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(width);
    }
    expect(panel.width, 'readable width').toBeGreaterThan(400);
    if (beside) expect(panel.x).toBeGreaterThanOrEqual(stage.x + stage.width);
    else expect(panel.y).toBeGreaterThanOrEqual(stage.y + stage.height);
    await page.screenshot({ path: test.info().outputPath(`layout-${width}.png`) });
  });
}
