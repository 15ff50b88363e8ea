import type { Page } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { gameState, openLobby, quickPlay, secondPlayer } from '../support/game-helpers.js';

test.use({
  // Two pages render on one shared software GPU here: a seat may take longer than 5 s to be used.
  gameServerArgs: [
    '--bot-count',
    '6',
    '--seed',
    '7',
    '--score-limit',
    '100000',
    '--seat-reservation-seconds',
    '20',
  ],
  viewport: { width: 640, height: 400 },
});

test('scoreboard on Tab and by button, bot markers without emoji, ping and tick health', async ({
  page,
  gameServer,
}) => {
  await openLobby(page, gameServer, 'Ada');
  await quickPlay(page);
  // Ping arrives with the first room.ping() answer; the server's load with the patches.
  await expect(page.getByTestId('net-status')).toHaveText(/^\d+ ms · server (ok|busy)$/, { timeout: 15_000 });

  await page.locator('[data-testid="play-field"]').click({ position: { x: 20, y: 380 } });
  await page.keyboard.down('Tab');
  const board = page.getByRole('region', { name: 'Scoreboard' });
  await expect(board).toBeVisible();
  await expect(board.locator('tbody tr')).toHaveCount(6);
  await expect(board.locator('tr.self')).toContainText('Ada');
  // Bots are marked by the CSS icon from isBot; no name carries an emoji.
  const bots = board.locator('.player-name.is-bot');
  await expect(bots).toHaveCount(5);
  const marker = await bots.first().evaluate((el) => {
    const before = getComputedStyle(el, '::before');
    return { width: before.width, mask: before.maskImage || before.webkitMaskImage };
  });
  expect(marker.mask).toContain('data:image/svg+xml');
  expect(Number.parseFloat(marker.width)).toBeGreaterThan(8);
  const names = await board.locator('.player-name').allTextContents();
  for (const name of names) expect(name).not.toMatch(/\p{Extended_Pictographic}/u);
  await page.screenshot({ path: test.info().outputPath('scoreboard.png') });
  await page.keyboard.up('Tab');
  await expect(board).toBeHidden();

  // Phones: the button toggles it.
  await page.getByRole('button', { name: 'Scores' }).click();
  await expect(board).toBeVisible();
  await page.getByRole('button', { name: 'Scores' }).click();
  await expect(board).toBeHidden();
  expect((await gameState(page)).screen).toBe('game');
});

test('the minimap shows planets in owner colours and you', async ({ page, gameServer }) => {
  await openLobby(page, gameServer, 'Ada');
  await quickPlay(page);
  const minimap = page.getByTestId('minimap');
  await expect(minimap).toBeVisible();
  // Count pixels by kind: neutral green planets and the white dot that is you.
  const counts = async () =>
    minimap.evaluate((canvas: HTMLCanvasElement) => {
      const ctx = canvas.getContext('2d');
      if (!ctx) return { green: 0, white: 0 };
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      let green = 0;
      let white = 0;
      for (let i = 0; i < data.length; i += 4) {
        const [r, g, b, a] = [data[i] ?? 0, data[i + 1] ?? 0, data[i + 2] ?? 0, data[i + 3] ?? 0];
        if (a > 200 && Math.abs(r - 82) < 6 && Math.abs(g - 165) < 6 && Math.abs(b - 64) < 6) green++;
        if (a > 200 && r > 245 && g > 245 && b > 245) white++;
      }
      return { green, white };
    });
  await expect.poll(async () => (await counts()).green, { timeout: 15_000 }).toBeGreaterThan(20);
  await expect.poll(async () => (await counts()).white, { timeout: 15_000 }).toBeGreaterThan(3);
  await minimap.screenshot({ path: test.info().outputPath('minimap.png') });
});

/** Waits until the page joined a room (or came back to the lobby with a message) and says which. */
async function joinedRoom(page: Page): Promise<string | null> {
  const handle = await page.waitForFunction(
    () => {
      const hook = (
        window as unknown as { __game: { roomId(): string | null; state(): { lobbyMessage: string | null } } }
      ).__game;
      return hook.roomId() ?? (hook.state().lobbyMessage ? `lobby: ${hook.state().lobbyMessage}` : null);
    },
    null,
    { timeout: 60_000 },
  );
  return (await handle.jsonValue()) as string | null;
}

test('an invite link brings a friend into the same room; an unknown code is refused clearly', async ({
  page,
  browser,
  gameServer,
}) => {
  test.setTimeout(240_000);
  await openLobby(page, gameServer, 'Host');
  await quickPlay(page);
  await page.getByRole('button', { name: 'Settings' }).click();
  const code = (await page.getByTestId('room-code').textContent()) ?? '';
  expect(code).toMatch(/^[A-Za-z0-9_-]{4,32}$/);

  const friend = await secondPlayer(browser, gameServer, 'Friend');
  // `?still` freezes the landing background: two pages render on one software GPU here.
  await friend.page.goto(gameServer.url(`/?still&room=${code}`));
  // A typed code that names no room says so in the lobby instead of failing silently.
  await friend.page.getByLabel('Room code').fill(' noSuchRoom1 ');
  await friend.page.getByRole('button', { name: 'Join', exact: true }).click();
  expect(await joinedRoom(friend.page)).toMatch(/^lobby: Could not join/);
  await friend.page.getByRole('button', { name: "Join your friend's room" }).click();
  expect(await joinedRoom(friend.page)).toBe(code);
  await friend.context.close();
});

test('a private room stays out of the lobby and a friend joins it by the invite link', async ({
  page,
  browser,
  gameServer,
}) => {
  test.setTimeout(400_000);
  await openLobby(page, gameServer, 'Host', '?still');
  await quickPlay(page, 'Create private room');
  await page.getByRole('button', { name: 'Settings' }).click();
  await expect(page.getByTestId('private-room')).toBeVisible();
  await expect(page.getByTestId('private-badge')).toBeVisible();
  const code = (await page.getByTestId('room-code').textContent()) ?? '';
  expect(code).toMatch(/^[A-Za-z0-9_-]{4,32}$/);
  await page.screenshot({ path: test.info().outputPath('private-room-settings.png') });

  const friend = await secondPlayer(browser, gameServer, 'Friend');
  await friend.page.goto(gameServer.url('/?still'));
  // The public room is listed; the private one is in no listing.
  await expect(friend.page.locator('.room-card').first()).toBeVisible({ timeout: 30_000 });
  await expect(friend.page.locator(`.room-card[data-room-id="${code}"]`)).toHaveCount(0);
  await friend.page.screenshot({ path: test.info().outputPath('lobby-private-button.png') });
  const listed = (await (await fetch(gameServer.url('/rooms'))).json()) as { roomId: string }[];
  expect(listed.length).toBeGreaterThan(0);
  expect(listed.map((r) => r.roomId)).not.toContain(code);
  // The invite link is the way in.
  await friend.page.goto(gameServer.url(`/?still&room=${code}`));
  await friend.page.getByRole('button', { name: "Join your friend's room" }).click();
  expect(await joinedRoom(friend.page)).toBe(code);
  // Same room, seen from the friend's side (the host's page may lag under a shared software GPU).
  await expect
    .poll(async () => Object.values((await gameState(friend.page)).players).map((p) => p.name), {
      timeout: 60_000,
    })
    .toContain('Host');
  // The friend's HUD says the room is private too (the server's welcome tells everyone in it).
  await expect(friend.page.getByTestId('private-badge')).toBeVisible();
  await expect(friend.page.getByTestId('net-status')).toContainText(/^Private room · /);
  await friend.page.getByRole('button', { name: 'Settings' }).click();
  await expect(friend.page.getByTestId('private-room')).toBeVisible();
  await friend.page.screenshot({ path: test.info().outputPath('private-room-friend.png') });
  await friend.context.close();
});
