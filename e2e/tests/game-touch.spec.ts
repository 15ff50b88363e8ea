import type { CDPSession } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { clientStats, frameCharacters, gameState, openLobby, quickPlay } from '../support/game-helpers.js';

test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'],
  viewport: { width: 360, height: 640 },
  hasTouch: true,
  isMobile: true,
});

const HIDE_WORLD =
  '.world-canvas, .overlay-canvas, .world-hud, .score-value, .score-fill, .kill-feed { display: none !important; }';

type Point = { x: number; y: number; id: number };
const touch = (cdp: CDPSession, type: 'touchStart' | 'touchMove' | 'touchEnd', points: Point[]) =>
  cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points });

test('phone: the joystick moves, a tap and a second finger shoot; layout baseline', async ({
  page,
  gameServer,
}) => {
  test.setTimeout(150_000);
  await openLobby(page, gameServer, 'Thumb');
  await quickPlay(page);
  const cdp = await page.context().newCDPSession(page);
  const start = (await frameCharacters(page)).find((c) => c.isSelf);
  expect(start).toBeDefined();

  // Drag beyond 8 px from (100, 500): the dynamic joystick appears and pushes left, then up.
  await touch(cdp, 'touchStart', [{ x: 100, y: 500, id: 1 }]);
  await touch(cdp, 'touchMove', [{ x: 40, y: 440, id: 1 }]);
  await expect
    .poll(
      async () => {
        const me = (await frameCharacters(page)).find((c) => c.isSelf);
        return me && start ? Math.hypot(me.x - start.x, me.y - start.y) : 0;
      },
      { timeout: 30_000 },
    )
    .toBeGreaterThan(150);

  // A second finger shoots while held.
  await touch(cdp, 'touchStart', [
    { x: 40, y: 440, id: 1 },
    { x: 300, y: 200, id: 2 },
  ]);
  await expect.poll(async () => (await clientStats(page)).shotsFired, { timeout: 30_000 }).toBeGreaterThan(0);
  await touch(cdp, 'touchEnd', []);
  // A quick tap shoots too (counted once the held finger's shots have all come back).
  await page.waitForTimeout(1500);
  const afterHold = (await clientStats(page)).shotsFired;
  await page.touchscreen.tap(250, 150);
  await expect
    .poll(async () => (await clientStats(page)).shotsFired, { timeout: 30_000 })
    .toBeGreaterThan(afterHold);
  expect((await gameState(page)).screen).toBe('game');

  // Phone layout: the HUD (score bar, settings) around the world; the world itself is masked.
  await page.getByRole('button', { name: 'Settings' }).click();
  await expect(page.getByLabel('Vibration')).toBeVisible();
  // The world moves on its own: hide it (its gradient backdrop stays) and mask the live scores.
  await page.addStyleTag({ content: HIDE_WORLD });
  // Ping, the minimap and the room code change on their own: masked, they keep their place.
  await expect(page).toHaveScreenshot('phone.png', {
    mask: [page.getByTestId('net-status'), page.getByTestId('minimap'), page.getByTestId('room-code')],
  });
});
