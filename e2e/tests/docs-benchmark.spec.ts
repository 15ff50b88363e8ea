import { expect, test, waitForReady } from '../support/docs-server.js';
import { distinctColors, readPixels } from '../support/pixels.js';

test('the benchmark runs in the browser and charts frame time against object count', async ({
  page,
  docs,
}) => {
  // A tiny run: three object counts, one light setting, three measured frames each.
  await page.goto(docs.url('?w=200&h=120&autorun=1&counts=20,80,320&lights=2&frames=3#/benchmark'));
  await waitForReady(page, 80_000);
  await expect(page.locator('.bench-status').first()).toHaveText('Done.');
  const rows = page.locator('table tbody tr');
  await expect(rows).toHaveCount(3);
  await expect(rows.first().locator('td').first()).toHaveText('20');
  // One polyline with one point per object count, all at finite positive times.
  await expect(page.locator('svg.chart polyline')).toHaveCount(1);
  await expect(page.locator('svg.chart circle')).toHaveCount(3);
  const medians = await rows.evaluateAll((trs) => trs.map((tr) => Number(tr.children[2]?.textContent)));
  for (const ms of medians) expect(ms).toBeGreaterThan(0);
  expect(distinctColors(await readPixels(page.locator('.bench-stage canvas')))).toBeGreaterThan(20);
});
