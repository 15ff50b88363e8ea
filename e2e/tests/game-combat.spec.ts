import { expect, test } from '../support/fixtures.js';
import {
  clientStats,
  frameCharacters,
  gameState,
  openLobby,
  quickPlay,
  screenOf,
  secondPlayer,
} from '../support/game-helpers.js';

// One planet only (a 1000-unit world holds just the origin planet), no bots: the two players meet.
test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'],
  viewport: { width: 600, height: 200 },
});

const KEYS: [string, number][] = [
  ['KeyD', 0],
  ['KeyW', 90],
  ['KeyA', 180],
  ['KeyS', 270],
];

test('two players see each other, a shot lowers health, a kill reads as one and the kill cam follows the killer', async ({
  page,
  browser,
  gameServer,
}) => {
  test.setTimeout(180_000);
  await openLobby(page, gameServer, 'Alice');
  await quickPlay(page);
  const bob = await secondPlayer(browser, gameServer, 'Bob');
  await quickPlay(bob.page);
  const aliceId = (await gameState(page)).self.id as string;
  const bobId = (await gameState(bob.page)).self.id as string;
  expect((await gameState(page)).players[bobId]?.name).toBe('Bob');

  // Alice walks or flies toward Bob (keyboard) while aiming at him with the mouse and holding the
  // button once he is on her screen, until the server reports a hit on Bob.
  let held: string | null = null;
  const before = (await gameState(bob.page)).self.health;
  let sawEachOther = false;
  for (let i = 0; i < 150 && (await clientStats(bob.page)).hitsTaken === 0; i++) {
    const me = (await frameCharacters(page)).find((c) => c.isSelf);
    const him = (await frameCharacters(bob.page)).find((c) => c.isSelf);
    if (me && him) {
      const deg = (Math.atan2(him.y - me.y, him.x - me.x) * 180) / Math.PI;
      const off = (a: number) => Math.abs(((deg - a + 540) % 360) - 180);
      const key =
        Math.hypot(him.x - me.x, him.y - me.y) < 400
          ? null
          : KEYS.reduce((best, k) => (off(k[1]) < off(best[1]) ? k : best))[0];
      if (key !== held) {
        if (held) await page.keyboard.up(held);
        if (key) await page.keyboard.down(key);
        held = key;
      }
    }
    const target = await screenOf(page, bobId);
    if (target) {
      sawEachOther ||= (await frameCharacters(bob.page)).some((c) => c.id === aliceId);
      await page.mouse.move(target.x, target.y);
      await page.mouse.down();
    }
    await page.waitForTimeout(300);
  }
  if (held) await page.keyboard.up(held);
  await page.mouse.up();
  expect(sawEachOther).toBe(true);
  expect((await clientStats(page)).shotsFired).toBeGreaterThan(0);
  await expect
    .poll(async () => (await gameState(bob.page)).self.health, { timeout: 15_000 })
    .toBeLessThan(before);
  // Bob's tag in Alice's view shows the lowered health too.
  await expect
    .poll(async () => Number(await page.locator(`.tag[data-id="${bobId}"]`).getAttribute('data-health')), {
      timeout: 15_000,
    })
    .toBeLessThan(before);

  // Keep shooting until Bob falls: the kill feed and the scoreboard of both show Alice's kill.
  for (let i = 0; i < 200 && ((await gameState(page)).players[bobId]?.deaths ?? 0) === 0; i++) {
    const target = await screenOf(page, bobId);
    if (target) {
      await page.mouse.move(target.x, target.y);
      await page.mouse.down();
    }
    await page.waitForTimeout(300);
  }
  await page.mouse.up();
  expect((await gameState(page)).players[aliceId]?.kills).toBe(1);

  for (const p of [page, bob.page]) {
    const line = p.getByRole('list', { name: 'Kill feed' }).locator('li').last();
    await expect(line).toContainText(/Alice\s*✸\s*killed\s*Bob/);
    await expect(line.locator('.kill-icon')).toHaveClass(/team-/);
    await expect(line.locator('span').first()).toHaveClass(/team-/);
  }
  await page.screenshot({ path: test.info().outputPath('kill-feed.png') });

  // Kill cam (the feed checked first, before its lines expire): dead, Bob reads "watching Alice" and his view is centred on her until he respawns.
  await expect(bob.page.getByText(/Reviving in \d+ · watching Alice/)).toBeVisible({ timeout: 5000 });
  const camera = () =>
    bob.page.evaluate((alice) => {
      const hook = (
        window as unknown as {
          __game: {
            frame(): {
              following: string | null;
              view: { x: number; y: number };
              characters: { id: string; x: number; y: number; isSelf: boolean }[];
            } | null;
          };
        }
      ).__game;
      const f = hook.frame();
      const target = f?.characters.find((c) => c.id === alice);
      const self = f?.characters.find((c) => c.isSelf);
      return {
        following: f?.following ?? null,
        offKiller: f && target ? Math.hypot(f.view.x - target.x, f.view.y - target.y) : Number.NaN,
        offSelf: f && self ? Math.hypot(f.view.x - self.x, f.view.y - self.y) : Number.NaN,
      };
    }, aliceId);
  // The camera eases toward the killer within a few hundred ms, then stays on her.
  await expect.poll(async () => (await camera()).offKiller, { timeout: 3000 }).toBeLessThan(100);
  let watched = 0;
  while (!(await gameState(bob.page)).self.alive) {
    const cam = await camera();
    if ((await gameState(bob.page)).self.alive) break;
    expect(cam.following).toBe(aliceId);
    expect(cam.offKiller).toBeLessThan(100);
    watched++;
    await bob.page.waitForTimeout(150);
  }
  expect(watched).toBeGreaterThan(3);
  // Respawned: the countdown and the kill cam end, the view is back on Bob.
  await expect(bob.page.getByText(/watching Alice/)).toHaveCount(0);
  await expect.poll(async () => (await camera()).offSelf, { timeout: 3000 }).toBeLessThan(100);
  expect((await camera()).following).toBeNull();
  await page.getByRole('button', { name: 'Scores' }).click();
  const board = page.getByRole('region', { name: 'Scoreboard' });
  const aliceRow = board.locator('tbody tr', { hasText: 'Alice' });
  await expect(aliceRow.locator('td').nth(0)).toHaveText('1');
  await expect(board.locator('tbody tr', { hasText: 'Bob' }).locator('td').nth(1)).toHaveText('1');
  await page.screenshot({ path: test.info().outputPath('scoreboard-kill.png') });
  await bob.context.close();
});
