import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test, waitForReady } from '../support/fixtures.js';
import { distinctColors, fractionNear, readPixels } from '../support/pixels.js';

test('the three-sdf2d README example is the page under test and draws its scene', async ({
  page,
  preview,
}) => {
  const readme = readFileSync(resolve(import.meta.dirname, '../../libs/three-sdf2d/README.md'), 'utf8');
  const pageSource = readFileSync(resolve(import.meta.dirname, '../pages/readme-three/main.ts'), 'utf8');
  const example = /```ts\n(import \* as THREE from 'three';[\s\S]*?)```/.exec(readme)?.[1];
  expect(example, 'README quick-start block').toBeTruthy();
  expect(pageSource).toContain(example!);

  await page.setViewportSize({ width: 800, height: 450 });
  await page.goto(preview.url('readme-three/'));
  await waitForReady(page);
  await page.waitForTimeout(500);
  const pixels = await readPixels(page, 'canvas');
  expect(distinctColors(pixels)).toBeGreaterThan(30);
  // The red ball (#d15652, lit) and the blue bar (#4069a5) are both on screen.
  expect(fractionNear(pixels, [209, 86, 82], 60)).toBeGreaterThan(0.005);
  expect(fractionNear(pixels, [64, 105, 165], 60)).toBeGreaterThan(0.002);
});
