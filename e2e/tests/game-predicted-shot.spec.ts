import { expect, test } from '../support/fixtures.js';
import { openLobby, quickPlay, screenOf } from '../support/game-helpers.js';
import { startLatencyProxy } from '../support/latency-proxy.js';
import { readPixels } from '../support/pixels.js';

// One planet, no bots: the player alone, standing on it.
test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000'],
  viewport: { width: 480, height: 320 },
});

/** Mean per-channel difference of two screenshots inside a box (CSS px = canvas px here). */
function boxDifference(
  a: Awaited<ReturnType<typeof readPixels>>,
  b: Awaited<ReturnType<typeof readPixels>>,
  box: { x0: number; y0: number; x1: number; y1: number },
): number {
  let sum = 0;
  let n = 0;
  for (let y = Math.max(0, Math.floor(box.y0)); y < Math.min(a.height, box.y1); y++) {
    for (let x = Math.max(0, Math.floor(box.x0)); x < Math.min(a.width, box.x1); x++) {
      const i = (y * a.width + x) * 4;
      for (let c = 0; c < 3; c++) sum += Math.abs((a.data[i + c] ?? 0) - (b.data[i + c] ?? 0));
      n += 3;
    }
  }
  return sum / Math.max(1, n);
}

test('with 150 ms of latency the own shot is drawn in the frame after the click, at the muzzle', async ({
  page,
  gameServer,
}) => {
  test.setTimeout(120_000);
  const proxy = await startLatencyProxy(gameServer, 75);
  try {
    await openLobby(page, proxy, 'Lagged');
    await quickPlay(page);
    // The round trip the client measured includes the proxy's 150 ms.
    await expect
      .poll(() => page.evaluate(() => (window as unknown as { __game: { rtt(): number } }).__game.rtt()), {
        timeout: 20_000,
      })
      .toBeGreaterThan(140);
    const selfId = await page.evaluate(() =>
      (window as unknown as { __game: { selfId(): string } }).__game.selfId(),
    );
    // Let the character settle on the planet, aim to the right of the head.
    await page.waitForTimeout(1500);
    const head = await screenOf(page, selfId);
    if (!head) throw new Error('own character not on screen');
    const scale = await page.evaluate(() => {
      const hook = (window as unknown as { __game: { frame(): { view: { width: number; height: number } } } })
        .__game;
      const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="world"]');
      const rect = canvas?.getBoundingClientRect();
      const view = hook.frame().view;
      return rect ? Math.max(rect.width / view.width, rect.height / view.height) : 0;
    });
    await page.mouse.move(head.x + 120, head.y);
    // Time stops: frames are run one by one from here.
    await page.clock.install();
    await page.clock.pauseAt(Date.now() + 1000);
    await page.clock.runFor(50);
    const canvas = page.locator('[data-testid="world"]');
    const box = await canvas.boundingBox();
    if (!box) throw new Error('no world canvas');
    const before = await readPixels(canvas);
    await canvas.screenshot({ path: test.info().outputPath('frame-before-click.png') });
    const framesBefore = await page.evaluate(
      () => (window as unknown as { __game: { stats: { frames: number } } }).__game.stats.frames,
    );
    await page.evaluate(() => {
      const w = window as unknown as { pressed: boolean };
      w.pressed = false;
      addEventListener('pointerdown', () => (w.pressed = true), { capture: true });
    });
    await page.mouse.down();
    // Input reaches the page with a real frame; wait (in real time) until it has, then run one.
    for (let i = 0; i < 100; i++) {
      if (await page.evaluate(() => (window as unknown as { pressed: boolean }).pressed)) break;
      await page.waitForTimeout(10);
    }
    await page.clock.runFor(17);
    const after = await readPixels(canvas);
    // Time is stopped: a second screenshot is the same frame, kept for people to look at.
    await canvas.screenshot({ path: test.info().outputPath('frame-after-click.png') });
    const state = await page.evaluate(() => {
      const hook = (
        window as unknown as {
          __game: { stats: { frames: number }; frame(): { projectiles: { id: string }[] } };
        }
      ).__game;
      const frame = hook.frame() as unknown as {
        projectiles: { id: string; x: number; y: number }[];
        characters: { isSelf: boolean; circles: { x: number; y: number }[] }[];
      };
      const own = frame.projectiles.filter((p) => p.id.startsWith('own:'));
      const self = frame.characters.find((c) => c.isSelf)?.circles[0];
      return { frames: hook.stats.frames, own: own.length, shot: own[0], head: self };
    });
    await page.mouse.up();
    const k = scale;
    const cx = head.x - box.x;
    const cy = head.y - box.y;
    // The muzzle is 71 units right of the head centre; one frame of flight adds about 40.
    const muzzle = { x0: cx + 55 * k, y0: cy - 25 * k, x1: cx + 150 * k, y1: cy + 25 * k };
    const behind = { x0: cx - 150 * k, y0: cy - 25 * k, x1: cx - 55 * k, y1: cy + 25 * k };
    const atMuzzle = boxDifference(before, after, muzzle);
    const elsewhere = boxDifference(before, after, behind);
    console.info(
      `predicted shot, 150 ms RTT: ${state.frames - framesBefore} frame(s) after the click; mean change ` +
        `at the muzzle ${atMuzzle.toFixed(1)}, behind the head ${elsewhere.toFixed(1)} (0–255)`,
    );
    expect(state.frames - framesBefore).toBeLessThanOrEqual(2);
    expect(state.own).toBe(1);
    // The frame's own shot sits at the muzzle: about 71 units from the drawn head centre (the head
    // springs and the body's drawn correction fades, so give it ±30).
    const fromHead = Math.hypot(
      (state.shot?.x ?? 0) - (state.head?.x ?? 0),
      (state.shot?.y ?? 0) - (state.head?.y ?? 0),
    );
    expect(fromHead).toBeGreaterThan(40);
    expect(fromHead).toBeLessThan(130);
    expect(atMuzzle).toBeGreaterThan(4);
    expect(atMuzzle).toBeGreaterThan(elsewhere * 3);
  } finally {
    await proxy.stop();
  }
});
