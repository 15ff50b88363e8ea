import type { Page } from '@playwright/test';
import { expect, test, waitForReady } from '../support/fixtures.js';

interface Frame {
  wasHidden: boolean;
  time: number;
  delta: number;
  rawDelta: number;
  resumed: boolean;
  frame: number;
}
interface Runtime {
  frames: Frame[];
  changes: Array<{ level: number; previousLevel: number; reason: string; fps: number; at: number }>;
  measures: Array<{ fps: number; level: number; at: number }>;
  autoscaler: () => {
    level: number;
    scales: { distanceScale: number; lightsScale: number };
    enabled: boolean;
  };
  setIterations: (n: number) => void;
  running: () => boolean;
  hideFor: (ms: number) => void;
}

const runtime = <T>(page: Page, fn: (r: Runtime) => T | Promise<T>): Promise<T> =>
  page.evaluate(`(${fn.toString()})(window.__runtime)`) as Promise<T>;

test.describe('runAnimation', () => {
  test('passes time and delta on rAF and stops when the callback returns false', async ({
    page,
    preview,
  }) => {
    await page.goto(preview.url('runtime-loop/?mode=loop&frames=30'));
    await waitForReady(page);
    await expect.poll(() => runtime(page, (r) => r.running()), { timeout: 20_000 }).toBe(false);
    const frames = await runtime(page, (r) => r.frames);
    await page.waitForTimeout(300);
    expect(await runtime(page, (r) => r.frames.length)).toBe(30); // no tick after stopping
    expect(frames.map((f) => f.frame)).toEqual([...Array(30).keys()]);
    expect(frames[0]?.delta).toBe(0);
    let sum = 0;
    for (const f of frames.slice(1)) {
      expect(f.delta).toBeGreaterThan(0);
      expect(f.delta).toBeLessThanOrEqual(0.1);
      sum += f.delta;
    }
    expect(frames.at(-1)?.time).toBeCloseTo(sum, 6);
  });

  test('does not jump after the page was frozen (hidden tab) or stalled', async ({ page, preview }) => {
    await page.goto(preview.url('runtime-loop/?mode=loop'));
    await waitForReady(page);
    await expect.poll(() => runtime(page, (r) => r.frames.length)).toBeGreaterThan(10);
    // A hidden tab gets no animation frames for 1.5 s ...
    await runtime(page, (r) => r.hideFor(1500));
    await expect
      .poll(() => runtime(page, (r) => r.frames.filter((f) => f.resumed).length))
      .toBeGreaterThan(0);
    // ... and a visible page stalls for 1.2 s.
    await page.evaluate(() => {
      const end = performance.now() + 1200;
      while (performance.now() < end) {}
    });
    await expect
      .poll(() => runtime(page, (r) => r.frames.filter((f) => f.resumed).length))
      .toBeGreaterThan(1);
    const frames = await runtime(page, (r) => r.frames);
    const resumed = frames.filter((f) => f.resumed);
    const hidden = resumed.filter((f) => f.wasHidden);
    expect(hidden).toHaveLength(1);
    expect(hidden[0]?.rawDelta).toBeGreaterThan(1.4);
    expect(hidden[0]?.delta).toBeLessThan(0.05); // one ordinary frame, not the 1.5 s gap
    expect(resumed.some((f) => !f.wasHidden && f.rawDelta > 1.1)).toBe(true); // the stall
    for (let i = 1; i < frames.length; i++) {
      const a = frames[i - 1] as Frame;
      const b = frames[i] as Frame;
      expect(b.delta).toBeLessThanOrEqual(0.1);
      expect(b.time - a.time).toBeCloseTo(b.delta, 6);
    }
  });
});

test.describe('QualityAutoscaler in the browser', () => {
  test.describe.configure({ mode: 'serial' }); // frame times must not compete with each other
  test('lowers quality under a heavy GPU load and raises it when the load drops', async ({
    page,
    preview,
  }) => {
    test.setTimeout(120_000);
    await page.goto(preview.url('runtime-loop/?mode=autoscale&iterations=600&target=20'));
    await waitForReady(page);
    // Heavy: it must step down and reach the band (20 ± 5 fps) or the cheapest level.
    await expect
      .poll(
        () =>
          runtime(page, (r) => {
            const m = r.measures.at(-1);
            return r.changes.length > 0 && !!m && (m.fps >= 15 || m.level === 0);
          }),
        { timeout: 40_000, intervals: [500] },
      )
      .toBe(true);
    const heavy = await runtime(page, (r) => ({
      state: r.autoscaler(),
      changes: r.changes,
      measures: r.measures,
    }));
    console.info('heavy', JSON.stringify(heavy.measures.slice(-6)), JSON.stringify(heavy.changes));
    expect(heavy.changes[0]?.previousLevel).toBe(6); // sdf-2d's start, 0.33 / 1
    expect(heavy.state.level).toBeLessThan(6);
    expect(heavy.changes[0]?.reason).toBe('too-slow');
    // Light: a tenth of the work; quality must climb back within 20 s.
    await runtime(page, (r) => r.setIterations(20));
    await expect
      .poll(() => runtime(page, (r) => r.autoscaler().level), { timeout: 20_000, intervals: [500] })
      .toBeGreaterThan(heavy.state.level);
    const light = await runtime(page, (r) => ({ changes: r.changes, measures: r.measures }));
    console.info(
      'light',
      JSON.stringify(light.measures.slice(-6)),
      JSON.stringify(light.changes.slice(heavy.changes.length)),
    );
    const ups = light.changes.slice(heavy.changes.length);
    expect(ups.some((c) => c.reason === 'load-dropped' || c.reason === 'headroom')).toBe(true);
  });

  test('does nothing when switched off', async ({ page, preview }) => {
    await page.goto(preview.url('runtime-loop/?mode=autoscale&iterations=600&target=20&autoscale=off'));
    await waitForReady(page);
    await expect.poll(() => runtime(page, (r) => r.measures.length), { timeout: 30_000 }).toBeGreaterThan(2);
    const r = await runtime(page, (x) => ({
      changes: x.changes.length,
      state: x.autoscaler(),
      fps: x.measures.at(-1)?.fps,
    }));
    expect(r.changes).toBe(0);
    expect(r.state.enabled).toBe(false);
    expect(r.state.scales).toEqual({ distanceScale: 0.33, lightsScale: 1 });
    expect(r.fps ?? 99).toBeLessThan(15); // it was too slow, and still nothing changed
  });
});
