import { expect, test } from '../support/fixtures.js';
import { clientStats, gameState, openLobby, quickPlay } from '../support/game-helpers.js';

test.use({ gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'] });

test('a dropped socket shows reconnecting and comes back to the same character', async ({
  page,
  gameServer,
}) => {
  test.setTimeout(120_000);
  await openLobby(page, gameServer, 'Phoenix');
  await quickPlay(page);
  const id = (await gameState(page)).self.id;
  // The SDK only reconnects rooms that have been up for a moment.
  await page.waitForTimeout(1500);
  await page.evaluate(() =>
    (window as unknown as { __game: { dropConnection(): void } }).__game.dropConnection(),
  );
  await expect(page.getByTestId('reconnecting')).toBeVisible({ timeout: 10_000 });
  await expect.poll(async () => (await gameState(page)).connection, { timeout: 30_000 }).toBe('connected');
  await expect(page.getByTestId('reconnecting')).toBeHidden();
  const after = await gameState(page);
  expect(after.screen).toBe('game');
  expect(after.self.id).toBe(id);
  expect(Object.values(after.players).map((p) => p.name)).toContain('Phoenix');
  // Frames keep coming with the own character after the reconnection.
  const frames = (await clientStats(page)).frames;
  await expect
    .poll(async () => (await clientStats(page)).frames, { timeout: 20_000 })
    .toBeGreaterThan(frames + 2);
});

test.describe('failed reconnection', () => {
  // The refused reconnection attempts are logged by the browser and the SDK.
  test.use({ allowedConsoleErrors: [/WebSocket|reconnect|Failed to load|4003|not-a-token/i] });
  test('when the room cannot be rejoined, the lobby says so', async ({ page, gameServer }) => {
    test.setTimeout(120_000);
    await openLobby(page, gameServer, 'Orphan');
    await quickPlay(page);
    await page.waitForTimeout(1500);
    // Leave the room server-side by reconnecting with a token the server does not know.
    await page.evaluate(() => {
      const hook = (window as unknown as { __game: { dropConnection(spoil?: boolean): void } }).__game;
      hook.dropConnection(true);
    });
    await expect(page.getByRole('status').filter({ hasText: 'Connection lost' })).toBeVisible({
      timeout: 60_000,
    });
    expect((await gameState(page)).screen).toBe('lobby');
  });
});
