import { expect, test, waitForReady } from '../support/fixtures.js';
import { gameState, openLobby, quickPlay, secondPlayer } from '../support/game-helpers.js';

test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '7', '--score-limit', '100'],
  viewport: { width: 640, height: 560 },
});

test('landing page: name remembered, live room list, baseline screenshot', async ({ page, gameServer }) => {
  await openLobby(page, gameServer, 'Ada', '?still');
  await waitForReady(page);
  const name = page.getByLabel('Your name');
  await expect(name).toHaveValue('Ada');
  await name.fill('');
  await expect(page.getByRole('button', { name: 'Quick play' })).toBeDisabled();
  await name.fill('Grace');
  expect(await page.evaluate(() => localStorage.getItem('decla.red/name'))).toBe('Grace');
  // The server opens one room at start; the list shows it live.
  const card = page.locator('.room-card').first();
  await expect(card).toContainText('0/16 players');
  await expect(card).toContainText('round 1');
  // `?still` freezes the animated background at t = 0, so the whole page is a stable baseline.
  await expect(page).toHaveScreenshot('landing.png');
  const state = await gameState(page);
  expect(state.screen).toBe('lobby');
});

test('the room list stays live: a player joining elsewhere shows up', async ({
  page,
  browser,
  gameServer,
}) => {
  await openLobby(page, gameServer, 'Watcher');
  await expect(page.locator('.room-card').first()).toContainText('0/16 players');
  const other = await secondPlayer(browser, gameServer, 'Joiner');
  await quickPlay(other.page);
  await expect(page.locator('.room-card').first()).toContainText('1/16 players', { timeout: 15_000 });
  // The joiner holds a planet: the round progress on the card moves too.
  await expect(page.locator('.room-card').first()).not.toContainText('· 0 %', { timeout: 30_000 });
  await other.context.close();
});
