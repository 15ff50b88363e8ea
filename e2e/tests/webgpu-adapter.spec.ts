import { expect, test, waitForReady } from '../support/fixtures.js';

test('a WebGPU adapter is found and its device runs GPU work', async ({ page, preview }) => {
  await page.goto(preview.url('webgpu-probe/'));
  await waitForReady(page);
  const result = await page.evaluate(
    () => (window as unknown as { __webgpu: Record<string, unknown> }).__webgpu,
  );
  expect(result).toMatchObject({ hasApi: true, adapter: true });
  const [r, g, b, a] = result['firstPixel'] as number[];
  expect(r).toBe(255);
  expect(Math.abs(g! - 128)).toBeLessThanOrEqual(1);
  expect(b).toBe(0);
  expect(a).toBe(255);
});
