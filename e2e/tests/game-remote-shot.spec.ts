import type { Page } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { frameCharacters, gameState, openLobby, quickPlay, screenOf } from '../support/game-helpers.js';
import { startLatencyProxy } from '../support/latency-proxy.js';

// One planet, no bots: the two players stand on it and see the whole of it. Both pages' sockets
// (the proxy's too) come from 127.0.0.1: more than the public per-address default of 8.
test.use({
  gameServerArgs: ['--bot-count', '0', '--seed', '3', '--world-size', '1000', '--max-sockets-per-ip', '64'],
  // Small windows: two software-rendered pages share a busy machine; each frame step counts.
  viewport: { width: 360, height: 240 },
});

const KEYS: [string, number][] = [
  ['KeyD', 0],
  ['KeyW', 90],
  ['KeyA', 180],
  ['KeyS', 270],
];

/** One drawn frame of the observer: its time and the other player's projectiles in it. */
interface Drawn {
  now: number;
  shots: { id: string; x: number; y: number }[];
}

/** Records every new frame's remote projectiles (not the page's own, `own:…`) in the page. */
function record(page: Page): Promise<void> {
  return page.evaluate(() => {
    const w = window as unknown as {
      drawn: Drawn[];
      __game: { frame(): { now: number; projectiles: { id: string; x: number; y: number }[] } | null };
    };
    w.drawn = [];
    let last = -1;
    const tick = () => {
      const frame = w.__game.frame();
      if (frame && frame.now !== last) {
        last = frame.now;
        const shots = frame.projectiles
          .filter((p) => !p.id.startsWith('own:'))
          .map((p) => ({ id: p.id, x: p.x, y: p.y }));
        w.drawn.push({ now: frame.now, shots });
      }
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
}

test("with 150 ms of latency another player's shot moves smoothly across the screen", async ({
  page,
  browser,
  gameServer,
}) => {
  test.setTimeout(180_000);
  // The observer behind a 150 ms round trip; the shooter connects directly.
  const proxy = await startLatencyProxy(gameServer, 75);
  try {
    await openLobby(page, proxy, 'Watcher');
    await quickPlay(page);
    // A small window: its software rendering takes less of the machine from the watcher's frames.
    const context = await browser.newContext({ viewport: { width: 200, height: 140 }, deviceScaleFactor: 1 });
    const shooter = { context, page: await context.newPage() };
    await openLobby(shooter.page, gameServer, 'Shooter');
    await quickPlay(shooter.page);
    const shooterId = (await gameState(shooter.page)).self.id as string;
    // The round start puts the two teams on opposite sides: the watcher walks over (keyboard) until
    // the shooter is well inside its view.
    let held: string | null = null;
    for (let i = 0; i < 120; i++) {
      const me = (await frameCharacters(page)).find((c) => c.isSelf);
      const him = (await frameCharacters(shooter.page)).find((c) => c.isSelf);
      if (me && him && Math.hypot(him.x - me.x, him.y - me.y) < 700) break;
      const key =
        me && him
          ? KEYS.reduce((best, k) => {
              const deg = (Math.atan2(him.y - me.y, him.x - me.x) * 180) / Math.PI;
              const off = (a: number) => Math.abs(((deg - a + 540) % 360) - 180);
              return off(k[1]) < off(best[1]) ? k : best;
            })[0]
          : null;
      if (key !== held) {
        if (held) await page.keyboard.up(held);
        if (key) await page.keyboard.down(key);
        held = key;
      }
      await page.waitForTimeout(250);
    }
    if (held) await page.keyboard.up(held);
    await expect.poll(() => screenOf(page, shooterId), { timeout: 30_000 }).not.toBeNull();
    await page.waitForTimeout(1000);
    // The shooter aims over the watcher's head (toward it, lifted away from the planet, which
    // stands at the origin): its shots cross the watcher's whole view. It holds the trigger 6 s.
    const me = (await frameCharacters(page)).find((c) => c.isSelf);
    const him = (await frameCharacters(shooter.page)).find((c) => c.isSelf);
    const at = await screenOf(shooter.page, shooterId);
    if (!me || !him || !at) throw new Error('the players are not on their screens');
    const toward = { x: me.x - him.x, y: me.y - him.y };
    const out = Math.hypot(him.x, him.y) || 1;
    const reach = Math.hypot(toward.x, toward.y) || 1;
    const aim = { x: toward.x / reach + (0.5 * him.x) / out, y: toward.y / reach + (0.5 * him.y) / out };
    const aimLength = Math.hypot(aim.x, aim.y) || 1;
    await record(page);
    // Screen y points down.
    await shooter.page.mouse.move(at.x + (aim.x / aimLength) * 60, at.y - (aim.y / aimLength) * 60);
    await shooter.page.mouse.down();
    await shooter.page.waitForTimeout(6000);
    await shooter.page.mouse.up();
    await page.waitForTimeout(1500);
    const drawn = await page.evaluate(() => (window as unknown as { drawn: Drawn[] }).drawn);

    // Per projectile, its steps between consecutive frames that both drew it.
    const steps = new Map<string, { dt: number; d: number }[]>();
    for (let i = 1; i < drawn.length; i++) {
      const a = drawn[i - 1] as Drawn;
      const b = drawn[i] as Drawn;
      const dt = b.now - a.now;
      if (dt <= 0) continue;
      for (const s of b.shots) {
        const before = a.shots.find((p) => p.id === s.id);
        if (!before) continue;
        const list = steps.get(s.id) ?? [];
        list.push({ dt, d: Math.hypot(s.x - before.x, s.y - before.y) });
        steps.set(s.id, list);
      }
    }
    const seen = [...steps.values()];
    // Its per-frame distance: the rules' shot speed (game-core's PROJECTILE_SPEED, 2500 u/s, frame times in ms; the
    // e2e package does not depend on game-core) times the frame's time. No step may be more than
    // twice that (a correction, an entry with old values, a snap would be).
    const SPEED = 2500;
    let worst = 0;
    let frames = 0;
    for (const list of seen)
      for (const s of list) {
        worst = Math.max(worst, s.d / ((SPEED / 1000) * s.dt));
        frames++;
      }
    const medians = seen.map((list) => {
      const speeds = list.map((s) => s.d / s.dt).sort((x, y) => x - y);
      return Math.round((speeds[Math.floor(speeds.length / 2)] as number) * 1000);
    });
    console.log(
      `remote shots at 150 ms RTT: ${seen.length} shots over ${frames} frame steps (${drawn.length} frames); ` +
        `median speeds ${medians.join(', ')} u/s; largest step ${worst.toFixed(2)} × the per-frame distance`,
    );
    expect(seen.length).toBeGreaterThanOrEqual(2);
    expect(frames).toBeGreaterThanOrEqual(6);
    expect(worst).toBeLessThanOrEqual(2);
    await shooter.context.close();
  } finally {
    await proxy.stop();
  }
});
