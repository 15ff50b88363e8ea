import type { Page } from '@playwright/test';
import { expect, test, waitForReady } from '../support/fixtures.js';

interface State {
  level: number;
  settings: { distanceScale: number; lightsScale: number };
  insights: { fps: number; lights: { lights: number }; distance: { width: number } } | null;
}
interface Api {
  changes: Array<{ level: number; previousLevel: number; reason: string; fps: number; t: number }>;
  measures: Array<{ fps: number; level: number; t: number }>;
  setLoad: (heavy: boolean) => void;
  state: () => State;
}
const api = <T>(page: Page, fn: (a: Api) => T): Promise<T> =>
  page.evaluate(`(${fn.toString()})(window.__sdfAnimation)`) as Promise<T>;

test('runSdfAnimation autoscales a real SDF scene down under load and back up when it lightens', async ({
  page,
  preview,
}) => {
  test.setTimeout(180_000);
  await page.goto(preview.url('runtime-sdf-animation/'));
  await waitForReady(page, 120_000);
  // Heavy: twelve lights × 32 shadow steps at full lighting resolution is far below 10 fps here.
  await expect
    .poll(() => api(page, (a) => a.changes.filter((c) => c.reason === 'too-slow').length), {
      timeout: 60_000,
      intervals: [1000],
    })
    .toBeGreaterThan(0);
  await expect
    .poll(() => api(page, (a) => (a.measures.at(-1)?.fps ?? 0) >= 7 || a.state().level === 0), {
      timeout: 60_000,
      intervals: [1000],
    })
    .toBe(true);
  const heavy = await api(page, (a) => ({
    state: a.state(),
    changes: a.changes,
    measures: a.measures.slice(-4),
  }));
  console.info('heavy', JSON.stringify(heavy));
  expect(heavy.changes[0]?.previousLevel).toBe(6);
  expect(heavy.state.settings.lightsScale).toBeLessThan(1); // applied to the SDF renderer's settings
  expect(heavy.state.insights?.lights.lights).toBe(12);

  await api(page, (a) => a.setLoad(false));
  await expect
    .poll(() => api(page, (a) => a.state().level), { timeout: 40_000, intervals: [1000] })
    .toBeGreaterThan(heavy.state.level);
  const light = await api(page, (a) => ({
    state: a.state(),
    changes: a.changes,
    measures: a.measures.slice(-4),
  }));
  console.info('light', JSON.stringify(light));
  expect(light.state.insights?.lights.lights).toBe(1);
  // Frames still in the measuring window when the load drops (or a busy shared machine) may cost
  // one more step down; what matters in a real browser is that the scaler climbs back. The strict
  // no-oscillation property is proven with a simulated clock in test/runtime/autoscaler.test.ts.
  const after = light.changes.slice(heavy.changes.length);
  const ups = after.filter((c) => c.level > c.previousLevel).length;
  expect(ups).toBeGreaterThan(0);
  expect(ups).toBeGreaterThan(after.length - ups);
  expect(light.state.level).toBeGreaterThan(heavy.state.level);
});

test('runSdfAnimation keeps animating through random simulated context losses', async ({ page, preview }) => {
  test.setTimeout(180_000);
  await page.goto(preview.url('runtime-sdf-animation/?chaos&width=200&height=150'));
  await waitForReady(page, 120_000);
  type Chaos = { cycles: number; restores: number; drawnAfterRestore: number; frames: number; lost: boolean };
  const chaos = () =>
    page.evaluate(() =>
      (window as unknown as { __sdfAnimation: { chaos: () => Chaos } }).__sdfAnimation.chaos(),
    );
  await expect
    .poll(async () => (await chaos()).cycles, { timeout: 120_000, intervals: [1000] })
    .toBeGreaterThanOrEqual(8);
  await page.evaluate(() =>
    (window as unknown as { __sdfAnimation: { stopChaos: () => void } }).__sdfAnimation.stopChaos(),
  );
  await expect.poll(async () => (await chaos()).lost, { timeout: 10_000 }).toBe(false);
  const before = (await chaos()).frames;
  await expect.poll(async () => (await chaos()).frames, { timeout: 20_000 }).toBeGreaterThan(before + 3);
  const end = await chaos();
  console.info(JSON.stringify(end));
  expect(end.restores).toBe(end.cycles);
  expect(end.drawnAfterRestore).toBeGreaterThanOrEqual(end.restores - 1); // the loop went on after each
  // The scene is drawn again: the canvas is not blank.
  const insights = await page.evaluate(
    () => (window as unknown as { __sdfAnimation: { state: () => State } }).__sdfAnimation.state().insights,
  );
  expect(insights?.lights.lights).toBe(1);
});
