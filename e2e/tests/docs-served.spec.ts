import { expect, test, waitForReady } from '../support/fixtures.js';
import { distinctColors, readPixels } from '../support/pixels.js';

// The start command serves the built docs under /docs/ beside the game (apps/server's static handler).
test('the game server serves the docs, their API reference and a live demo under /docs/', async ({
  page,
  gameServer,
}) => {
  await page.goto(gameServer.url('docs/'));
  await waitForReady(page);
  await expect(page.locator('h1').first()).toHaveText('three-sdf2d');

  await page.goto(gameServer.url('docs/api/index.html'));
  await expect(page).toHaveTitle(/three-sdf2d/);

  // Lazy demo chunks and their ?raw sources resolve under the /docs/ base.
  await page.goto(gameServer.url('docs/?w=160&h=100#/demo/metaballs'));
  await waitForReady(page, 80_000);
  expect(distinctColors(await readPixels(page.locator('.demo-stage canvas')))).toBeGreaterThan(20);
});
