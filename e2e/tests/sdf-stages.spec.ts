import { expect, test, waitForReady } from '../support/fixtures.js';

// One smoke test per stage of the frame pipeline, each made through the backend seam and run on
// its own (libs/three-sdf2d/test/stage-smoke.test.ts fails when a backend stage has none here).

test.beforeEach(async ({ page, preview }) => {
  await page.goto(preview.url('sdf-stages/'));
  await waitForReady(page);
});

type Smoke = Record<string, unknown>;
const smoke = (page: import('@playwright/test').Page, name: string) =>
  page.evaluate(
    (n) => (window as unknown as { stages: { smoke(n: string): Promise<Smoke> } }).stages.smoke(n),
    name,
  );

test('stage createField draws the field in a handful of draws and uploads nothing the second time', async ({
  page,
}) => {
  const r = (await smoke(page, 'field')) as {
    draws: number;
    used: number[];
    centre: number[];
    clamp: number;
    distanceCentre: number;
    distanceInside: number;
    distanceOutside: number;
    uploadedFirst: number;
    uploadedSecond: number;
  };
  expect(r.draws).toBeGreaterThanOrEqual(1);
  expect(r.draws).toBeLessThanOrEqual(4);
  expect(r.used).toEqual([64, 64]);
  expect(r.centre.slice(0, 3)).toEqual([255, 0, 0]);
  // Texel centres at x + 0.5 from a radius-10 circle at 32: 8.5 → −1.5, 12.5 → 2.5; its centre
  // lies deeper than the field's clamp distance.
  expect(r.distanceInside).toBeCloseTo(-1.5, 1);
  expect(r.distanceOutside).toBeCloseTo(2.5, 1);
  expect(r.distanceCentre).toBeCloseTo(-r.clamp, 1);
  expect(r.uploadedFirst).toBeGreaterThan(0);
  expect(r.uploadedSecond).toBe(0);
});

test('stage createLightSums sums a light, shadows it behind the circle, and reports an empty frame', async ({
  page,
}) => {
  const r = (await smoke(page, 'lightSums')) as {
    draws: number;
    empty: boolean;
    nearLight: number;
    shadowed: number;
    open: number;
    unshadowedBehind: number;
    emptyWithout: boolean;
  };
  expect(r.draws).toBe(1);
  expect(r.empty).toBe(false);
  expect(r.nearLight).toBeGreaterThan(0.05);
  // Behind the circle the shadowed sum holds clearly less than as far from the light in the open; the
  // unshadowed sum (light penetration) still has light there.
  expect(r.open).toBeGreaterThan(0.02);
  expect(r.shadowed).toBeLessThan(r.open * 0.7); // measured 0.56: a soft shadow at half resolution
  expect(r.unshadowedBehind).toBeGreaterThan(r.open * 0.5);
  expect(r.emptyWithout).toBe(true);
});

test('stage createGi writes a GI light the shading adds: the floor by a glowing circle brightens', async ({
  page,
}) => {
  const r = (await smoke(page, 'gi')) as {
    direct: { floor: number[]; giDraws: number };
    gi: { floor: number[]; giDraws: number; giTexture: boolean; giUvScale: number[] };
  };
  expect(r.gi.giDraws).toBeGreaterThanOrEqual(3);
  expect(r.gi.giTexture).toBe(true);
  for (const s of r.gi.giUvScale) expect(s).toBeGreaterThan(0);
  const sum = (c: number[]) => c[0]! + c[1]! + c[2]!;
  expect(sum(r.gi.floor)).toBeGreaterThan(sum(r.direct.floor) + 20);
});

test('stage createShading lights the field into the canvas: bright by the light, dark in the shadow', async ({
  page,
}) => {
  const r = (await smoke(page, 'shading')) as {
    draws: number;
    nearLight: number[];
    shadowed: number[];
    open: number[];
  };
  expect(r.draws).toBe(1);
  const sum = (c: number[]) => c[0]! + c[1]! + c[2]!;
  expect(sum(r.nearLight)).toBeGreaterThan(600);
  // The white floor: lit in the open, darker behind the circle at the same distance from the light.
  expect(sum(r.open)).toBeGreaterThan(150);
  expect(sum(r.shadowed)).toBeLessThan(sum(r.open) * 0.7);
});
