import { expect, test } from '../support/fixtures.js';
import { clientStats, gameState, openLobby, planetScreenCentre, quickPlay } from '../support/game-helpers.js';
import { pixelAt, readPixels } from '../support/pixels.js';

test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'],
  viewport: { width: 480, height: 320 },
});

test('holding a planet raises the team score, with an ownership ring and +1 pop-ups', async ({
  page,
  gameServer,
}) => {
  test.setTimeout(120_000);
  await openLobby(page, gameServer, 'Holder');
  await quickPlay(page);
  const team = (await gameState(page)).self.team;
  // The only planet: the player falls onto it and stands there; it turns to their team.
  await expect
    .poll(async () => (await gameState(page)).round.scores[team], { timeout: 60_000, intervals: [1000] })
    .toBeGreaterThan(0);
  const first = (await gameState(page)).round.scores[team] ?? 0;
  await expect
    .poll(async () => (await gameState(page)).round.scores[team], { timeout: 30_000, intervals: [1000] })
    .toBeGreaterThan(first);
  expect((await gameState(page)).round.scores[1 - team]).toBe(0);
  // The minimap shows the captured (only) planet in the team's colour, and nothing neutral is left.
  const teamRgb = team === 0 ? [0x40, 0x69, 0xa5] : [0xd1, 0x56, 0x52];
  const minimapPixels = () =>
    page.getByTestId('minimap').evaluate((canvas: HTMLCanvasElement, rgb: number[]) => {
      const ctx = canvas.getContext('2d');
      if (!ctx) return { team: 0, neutral: 0 };
      const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      const near = (i: number, c: number[]) =>
        (data[i + 3] ?? 0) > 200 && c.every((v, k) => Math.abs((data[i + k] ?? 0) - v) < 6);
      let own = 0;
      let neutral = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (near(i, rgb)) own++;
        if (near(i, [82, 165, 64])) neutral++;
      }
      return { team: own, neutral };
    }, teamRgb);
  await expect.poll(async () => (await minimapPixels()).team, { timeout: 15_000 }).toBeGreaterThan(20);
  expect((await minimapPixels()).neutral).toBe(0);
  await page.getByTestId('minimap').screenshot({ path: test.info().outputPath('minimap-captured.png') });
  // The HUD shows it: the score bar's number, the ring's owner, a "+1".
  await expect(page.getByTestId(team === 0 ? 'score-decla' : 'score-red')).not.toHaveText('0');
  await expect(page.locator(`.planet-ring[data-owner="${team}"]`).first()).toBeAttached({ timeout: 30_000 });
  await expect(page.locator('.popup', { hasText: '+1' }).first()).toBeAttached({ timeout: 30_000 });
  expect((await clientStats(page)).frames).toBeGreaterThan(3);

  // The world canvas tints the held planet in the team's colour (blue-ish for decla, red-ish for red).
  const centre = await planetScreenCentre(page);
  expect(centre).not.toBeNull();
  const pixels = await readPixels(page, '[data-testid="world"]');
  const [r, , b] = pixelAt(pixels, Math.round(centre?.x ?? 0), Math.round(centre?.y ?? 0));
  if (team === 0) expect(b).toBeGreaterThan(r);
  else expect(r).toBeGreaterThan(b);

  // Game layout baseline: the HUD around a hidden world (the world and live numbers move on their own).
  await page.addStyleTag({
    content:
      '.world-canvas, .overlay-canvas, .world-hud, .score-value, .score-fill, .kill-feed { display: none !important; }',
  });
  // Ping and the minimap change on their own: masked boxes keep their place in the layout.
  await expect(page).toHaveScreenshot('game.png', {
    mask: [page.getByTestId('net-status'), page.getByTestId('minimap')],
  });

  // Every 15 s the client reports its frame rate and render scales; the server's metrics count them.
  await expect.poll(async () => (await clientStats(page)).statsSent, { timeout: 30_000 }).toBeGreaterThan(0);
  await expect
    .poll(async () => {
      const text = await (await fetch(gameServer.url('/metrics'))).text();
      return Number(/^decla_client_fps_count(?:\{[^}]*\})? (\d+)/m.exec(text)?.[1] ?? 0);
    })
    .toBeGreaterThan(0);
});
