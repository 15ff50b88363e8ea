import { expect, test, waitForReady } from '../support/fixtures.js';

interface Result {
  differences: number[];
  referenceColors: number;
  restoreCount: number;
  settingsKept: boolean;
  framesDuringLoss: number;
  framesDrawn: number;
  programs: number;
  textures: number;
}

test('30 lose/restore cycles: no exception, the same pixels after every restore, settings kept', async ({
  page,
  preview,
}) => {
  test.setTimeout(480_000); // 30 restores, each recompiling every variant on SwiftShader
  await page.goto(preview.url('runtime-context/'));
  await waitForReady(page);
  const before = await page.evaluate(() =>
    (
      window as unknown as { __context: { baseline: () => { programs: number; textures: number } } }
    ).__context.baseline(),
  );
  const result = await page.evaluate(() =>
    (window as unknown as { __context: { run: (n: number) => Promise<Result> } }).__context.run(30),
  );
  console.info(
    JSON.stringify({ before, ...result, differences: result.differences.map((d) => d.toFixed(3)) }),
  );
  expect(result.referenceColors).toBeGreaterThan(50); // a real scene, not a blank canvas
  expect(result.restoreCount).toBe(30);
  expect(result.differences).toHaveLength(30);
  // Same scene, same settings, so the same pixels (a little slack for dithering noise).
  for (const d of result.differences) expect(d).toBeLessThan(0.5);
  expect(result.settingsKept).toBe(true);
  expect(result.framesDuringLoss).toBeGreaterThan(0); // the loop kept running, drawing nothing
  // Nothing accumulates across restores.
  expect(result.programs).toBeLessThanOrEqual(before.programs + 2);
  // ... and every variant was compiled again up front, not left to stall later frames.
  expect(result.programs).toBeGreaterThanOrEqual(before.programs - 2);
  expect(result.textures).toBeLessThanOrEqual(before.textures + 2);
});
