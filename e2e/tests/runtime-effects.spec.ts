import { expect, test, waitForReady } from '../support/fixtures.js';

type Pixels = number[][];
interface PassInsights {
  scale: number;
  width: number;
  height: number;
  gpuMs: number | null;
}
interface Insights {
  webglVersion: number;
  vendor: string;
  renderer: string;
  extensions: string[];
  programs: number;
  fps: number;
  drawCalls: number;
  cpuMs: number;
  gpuTimerAvailable: boolean;
  distance: PassInsights & {
    shapes: number;
    tiles: number;
    tilesDrawn: number;
    averageObjectsPerTile: number;
  };
  lights: PassInsights & { lights: number; lightsCulled: number };
}
interface Effects {
  running: Insights;
  duringLoss: Insights | null;
  afterRestore: Insights | null;
  blur: Record<'sharpA' | 'sharpB' | 'blended' | 'afterResize' | 'settled' | 'sharpAfterResize', Pixels>;
  composer: Record<'sharpA' | 'sharpB' | 'blended', Pixels>;
}

const toLinear = (v: number) => {
  const c = v / 255;
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
};
const toSrgb = (l: number) => 255 * (l <= 0.0031308 ? 12.92 * l : 1.055 * l ** (1 / 2.4) - 0.055);

test.describe('runtime effects', () => {
  let data: Effects;
  test.beforeEach(async ({ page, preview }) => {
    await page.goto(preview.url('runtime-effects/'));
    await waitForReady(page);
    data = await page.evaluate(() => (window as unknown as { __effects: Effects }).__effects);
  });

  test('insights report the context, passes, object counts, GPU time and fps', () => {
    const i = data.running;
    console.info(JSON.stringify({ ...i, extensions: i.extensions.length }));
    expect(i.webglVersion).toBe(2);
    expect(i.renderer.toLowerCase()).toContain('swiftshader');
    expect(i.extensions.length).toBeGreaterThan(5);
    expect(i.programs).toBeGreaterThan(0);
    expect(i.fps).toBeGreaterThan(0.5);
    expect(i.fps).toBeLessThan(200);
    expect(i.drawCalls).toBeGreaterThan(1);
    expect(i.distance.scale).toBe(0.5);
    expect(i.distance.width).toBe(120);
    expect(i.distance.height).toBe(80);
    expect(i.lights.scale).toBe(1);
    expect(i.lights.width).toBe(240);
    expect(i.distance.shapes).toBe(2);
    expect(i.distance.tiles).toBe(16);
    expect(i.distance.averageObjectsPerTile).toBeGreaterThan(0);
    expect(i.distance.averageObjectsPerTile).toBeLessThanOrEqual(2);
    expect(i.lights.lights).toBe(1);
    // GPU time where EXT_disjoint_timer_query_webgl2 exists, null (not 0, not made up) elsewhere.
    const hasTimer = i.extensions.includes('EXT_disjoint_timer_query_webgl2');
    expect(i.gpuTimerAvailable).toBe(hasTimer);
    for (const pass of [i.distance, i.lights]) {
      if (hasTimer) expect(pass.gpuMs).toBeGreaterThan(0);
      else expect(pass.gpuMs).toBeNull();
    }
    expect(data.duringLoss).toBeNull();
    expect(data.afterRestore?.programs).toBeGreaterThan(0);
    expect(data.afterRestore?.distance.shapes).toBe(2);
  });

  test('motion blur puts the new frame between the old and new pixels, and survives a resize', () => {
    const { sharpA, sharpB, blended, afterResize, settled, sharpAfterResize } = data.blur;
    console.info(JSON.stringify(data.blur));
    // Probe 0 is where the red circle was (A), probe 1 where it is now (B).
    for (const probe of [0, 1]) {
      const a = sharpA[probe] as number[];
      const b = sharpB[probe] as number[];
      const m = blended[probe] as number[];
      expect(Math.max(...a.slice(0, 3).map((v, c) => Math.abs(v - (b[c] ?? 0))))).toBeGreaterThan(60);
      for (let c = 0; c < 3; c++) {
        const lo = Math.min(a[c] ?? 0, b[c] ?? 0);
        const hi = Math.max(a[c] ?? 0, b[c] ?? 0);
        expect(m[c]).toBeGreaterThanOrEqual(lo - 2);
        expect(m[c]).toBeLessThanOrEqual(hi + 2);
        // amount 0.5: the average of the two frames in linear light.
        expect(
          Math.abs((m[c] ?? 0) - toSrgb(0.5 * toLinear(a[c] ?? 0) + 0.5 * toLinear(b[c] ?? 0))),
        ).toBeLessThan(4);
        // Strictly inside wherever the two frames differ clearly.
        if (hi - lo > 60) {
          expect(m[c]).toBeGreaterThan(lo + 10);
          expect(m[c]).toBeLessThan(hi - 10);
        }
      }
    }
    // MotionBlurPass in an EffectComposer blends the same way.
    const c = data.composer;
    console.info('composer', JSON.stringify(c));
    for (const probe of [0, 1]) {
      for (let ch = 0; ch < 3; ch++) {
        const a = c.sharpA[probe]?.[ch] ?? 0;
        const b = c.sharpB[probe]?.[ch] ?? 0;
        const m = c.blended[probe]?.[ch] ?? 0;
        expect(Math.abs(m - toSrgb(0.5 * toLinear(a) + 0.5 * toLinear(b)))).toBeLessThan(6);
      }
      expect(Math.abs((c.blended[probe]?.[1] ?? 0) - (c.sharpB[probe]?.[1] ?? 0))).toBeGreaterThan(30);
    }
    // After the resize the old trail is still blended in (not cleared, not garbage) ...
    const trail = afterResize[0] as number[];
    const now = sharpAfterResize[0] as number[];
    const old = sharpA[0] as number[];
    const gap = (x: number[], y: number[]) =>
      Math.max(...[0, 1, 2].map((c) => Math.abs((x[c] ?? 0) - (y[c] ?? 0))));
    expect(gap(trail, now)).toBeGreaterThan(10);
    expect(gap(trail, old)).toBeGreaterThan(10);
    // ... and it fades into the sharp image once the scene stands still.
    expect(gap(settled[0] as number[], now)).toBeLessThan(4);
    expect(gap(settled[1] as number[], sharpAfterResize[1] as number[])).toBeLessThan(4);
  });
});
