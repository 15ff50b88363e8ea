import { META_CIRCLE_SMOOTHING } from 'three-sdf2d';
import { metaClusterField } from '../pages/sdf-scenes/meta-cluster.js';
import { expect, test, waitForReady } from '../support/fixtures.js';
import { brightness, isRed, renderScene, world } from '../support/sdf-scenes.js';

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-scenes/'));
  await waitForReady(page);
});

// [scene, points inside (red), points outside (not red)] in world units of the 320×200 view.
const shapes: [string, [number, number][], [number, number][]][] = [
  [
    'circle',
    [
      [160, 100],
      [195, 100],
      [160, 65],
    ],
    [
      [205, 100],
      [160, 145],
      [20, 20],
    ],
  ],
  // The smooth union fills the neck between the two circles a little beyond a plain union.
  [
    'metaCircle',
    [
      [130, 100],
      [190, 100],
      [160, 100],
      [160, 112],
    ],
    [
      [160, 150],
      [230, 100],
    ],
  ],
  [
    'hexagon',
    [
      [160, 100],
      [205, 100],
      [160, 140],
    ],
    [
      [160, 147],
      [215, 100],
    ],
  ],
  [
    'rotatedRectangle',
    [
      [160, 100],
      [190, 130],
      [130, 70],
    ],
    [
      [190, 70],
      [130, 130],
    ],
  ],
  [
    'roundedBox',
    [
      [160, 100],
      [215, 100],
      [160, 135],
    ],
    [
      [218, 138],
      [225, 100],
    ],
  ],
  [
    'capsule',
    [
      [100, 100],
      [160, 115],
      [235, 100],
    ],
    [
      [160, 125],
      [245, 100],
    ],
  ],
  [
    'droplet',
    [
      [70, 100],
      [100, 135],
      [220, 100],
    ],
    [
      [220, 115],
      [100, 145],
      [236, 100],
    ],
  ],
  [
    'polygon',
    [
      [160, 80],
      [110, 55],
      [160, 150],
    ],
    [
      [110, 150],
      [230, 60],
    ],
  ],
  [
    'noisyPolygon',
    [
      [160, 100],
      [110, 60],
    ],
    [
      [160, 175],
      [40, 100],
    ],
  ],
  [
    'ring',
    [
      [210, 100],
      [160, 150],
      [160, 50],
    ],
    [
      [160, 100],
      [225, 100],
    ],
  ],
];

for (const [scene, inside, outside] of shapes) {
  test(`shape ${scene} covers the right pixels`, async ({ page }) => {
    const image = await renderScene(page, scene);
    for (const [x, y] of inside) expect(isRed(world(image, x, y)), `${scene} inside ${x},${y}`).toBe(true);
    for (const [x, y] of outside) {
      const c = world(image, x, y);
      expect(isRed(c), `${scene} outside ${x},${y}: ${c}`).toBe(false);
      expect(brightness(c), `${scene} background ${x},${y}`).toBeGreaterThan(150);
    }
  });
}

test('inverted tunnel: empty inside, red walls outside', async ({ page }) => {
  const image = await renderScene(page, 'invertedTunnel');
  expect(isRed(world(image, 160, 100))).toBe(false);
  expect(brightness(world(image, 160, 100))).toBeGreaterThan(150);
  expect(isRed(world(image, 160, 190))).toBe(true);
  expect(isRed(world(image, 160, 8))).toBe(true);
  expect(isRed(world(image, 5, 100))).toBe(true);
});

test('inverted world: objects become holes in red solid', async ({ page }) => {
  const image = await renderScene(page, 'invertedWorld');
  expect(isRed(world(image, 160, 100))).toBe(false);
  expect(brightness(world(image, 160, 100))).toBeGreaterThan(150);
  expect(isRed(world(image, 10, 10))).toBe(true);
  expect(isRed(world(image, 300, 190))).toBe(true);
});

test('colorful circles take per-instance palette colours; palette changes show next frame', async ({
  page,
}) => {
  const first = await renderScene(page, 'colorfulCircle');
  const [lr, lg, lb] = world(first, 100, 100);
  const [rr, rg, rb] = world(first, 220, 100);
  expect(lg).toBeGreaterThan(150);
  expect(Math.max(lr, lb)).toBeLessThan(90);
  expect(rb).toBeGreaterThan(150);
  expect(Math.max(rr, rg)).toBeLessThan(90);
  const swapped = await renderScene(page, 'colorfulCircle', {
    paletteAfter: [
      [0, 0, 0],
      [1, 0, 0],
      [1, 1, 0],
    ],
  });
  expect(isRed(world(swapped, 100, 100))).toBe(true);
  const [yr, yg, yb] = world(swapped, 220, 100);
  expect(Math.min(yr, yg)).toBeGreaterThan(150);
  expect(yb).toBeLessThan(90);
});

test('96 MetaCircles in one tile still blend as one smooth union (never cut into chunks)', async ({
  page,
}) => {
  const image = await renderScene(page, 'metaCluster');
  let checked = 0;
  let wrong = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < image.width; x++) {
      // World = pixels here (320×200, y-up); skip the antialiased band at the edge.
      const f = metaClusterField(x + 0.5, y + 0.5, META_CIRCLE_SMOOTHING);
      if (Math.abs(f) < 2) continue;
      checked++;
      if (isRed(world(image, x + 0.5, y + 0.5)) !== f < 0) wrong++;
    }
  }
  expect(checked).toBeGreaterThan(50_000);
  expect(wrong / checked).toBeLessThan(0.002);
});
