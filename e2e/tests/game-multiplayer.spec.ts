import { expect, test } from '../support/fixtures.js';
import { frameCharacters, gameState, openLobby, quickPlay, secondPlayer } from '../support/game-helpers.js';

test.use({ gameServerArgs: ['--bot-count', '0', '--seed', '7'] });

test('two players join one room and see each other', async ({ page, browser, gameServer }) => {
  await openLobby(page, gameServer, 'Alice');
  await quickPlay(page);
  const bob = await secondPlayer(browser, gameServer, 'Bob');
  await quickPlay(bob.page);
  await page.screenshot({ path: '/tmp/pw-game/alice.png' });

  const alice = await gameState(page);
  const bobState = await gameState(bob.page);
  expect(Object.keys(alice.players)).toHaveLength(2);
  expect(alice.self.id).not.toBe(bobState.self.id);
  // Each sees the other's name in the shared player list.
  await expect.poll(async () => Object.values((await gameState(page)).players).map((p) => p.name).sort()).toEqual([
    'Alice',
    'Bob',
  ]);
  await bob.context.close();
});
