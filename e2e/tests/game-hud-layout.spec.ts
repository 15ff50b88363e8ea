import type { Page } from '@playwright/test';
import { expect, test } from '../support/fixtures.js';
import { openLobby, quickPlay } from '../support/game-helpers.js';

// The HUD stays out of the way: on a phone, a laptop and a 1440p screen, the off-screen arrows
// never cover the score bar, ⚙, "Scores", the minimap or the ping corner, and the own name tag
// never covers the own character (it sits above it on the screen, whichever way the planet
// turns it). Bots off-screen give the arrows; walking around the planet turns the character.

test.use({ gameServerArgs: ['--bot-count', '8', '--seed', '7', '--score-limit', '100000'] });

interface Box {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

const OBSTACLES = ['.score-bar', '.settings-button', '.scoreboard-button', '.minimap', '.net-status'];

/** Rectangles of the arrows, the HUD controls, the own tag and the own character (CSS px). */
function layout(page: Page) {
  return page.evaluate((selectors) => {
    const box = (r: DOMRect) => ({ left: r.left, top: r.top, right: r.right, bottom: r.bottom });
    const visible = (el: Element) => !(el as HTMLElement).hidden && el.getBoundingClientRect().width > 0;
    const arrows = Array.from(document.querySelectorAll('.arrow')).filter(visible);
    const obstacles = selectors.flatMap((s) =>
      Array.from(document.querySelectorAll(s))
        .filter(visible)
        .map((el) => ({ name: s, ...box(el.getBoundingClientRect()) })),
    );
    const tag = document.querySelector('.tag.tag-self');
    const hook = (
      window as unknown as {
        __game: {
          frame(): {
            view: { x: number; y: number; width: number; height: number };
            characters: { isSelf: boolean; angle: number; circles: { x: number; y: number; r: number }[] }[];
          } | null;
        };
      }
    ).__game;
    const frame = hook.frame();
    const canvas = document.querySelector('[data-testid="world"]') as HTMLElement;
    const rect = canvas.getBoundingClientRect();
    const self = frame?.characters.find((c) => c.isSelf);
    let body: { left: number; top: number; right: number; bottom: number } | null = null;
    if (frame && self) {
      const k = Math.max(rect.width / frame.view.width, rect.height / frame.view.height);
      const xs = self.circles.map((c) => rect.left + rect.width / 2 + (c.x - frame.view.x) * k);
      const ys = self.circles.map((c) => rect.top + rect.height / 2 - (c.y - frame.view.y) * k);
      const rs = self.circles.map((c) => c.r * k);
      body = {
        left: Math.min(...xs.map((x, i) => x - (rs[i] ?? 0))),
        right: Math.max(...xs.map((x, i) => x + (rs[i] ?? 0))),
        top: Math.min(...ys.map((y, i) => y - (rs[i] ?? 0))),
        bottom: Math.max(...ys.map((y, i) => y + (rs[i] ?? 0))),
      };
    }
    return {
      arrows: arrows.map((a) => box(a.getBoundingClientRect())),
      obstacles,
      tag: tag ? box(tag.getBoundingClientRect()) : null,
      body,
      angle: self?.angle ?? 0,
    };
  }, OBSTACLES);
}

const overlaps = (a: Box, b: Box) =>
  a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

const VIEWPORTS = [
  { name: 'phone 360x640', width: 360, height: 640, touch: true },
  { name: 'desktop 1280x720', width: 1280, height: 720, touch: false },
  { name: 'desktop 2560x1440', width: 2560, height: 1440, touch: false },
];

for (const vp of VIEWPORTS) {
  test.describe(vp.name, () => {
    test.use({
      viewport: { width: vp.width, height: vp.height },
      hasTouch: vp.touch,
      isMobile: vp.touch,
      deviceScaleFactor: 1,
    });

    test('arrows clear of the controls, own tag clear of the own character, ⚙ unlit when closed', async ({
      page,
      gameServer,
    }) => {
      test.setTimeout(150_000);
      await openLobby(page, gameServer, 'Layout');
      await quickPlay(page);
      await expect
        .poll(async () => (await layout(page)).arrows.length, { timeout: 30_000 })
        .toBeGreaterThan(0);
      // Walk around the planet for a while: the character stands on its side and underside too.
      await page.keyboard.down('KeyD');
      let samples = 0;
      let arrowsSeen = 0;
      const angles = new Set<number>();
      for (let i = 0; i < 24; i++) {
        const l = await layout(page);
        arrowsSeen += l.arrows.length;
        for (const arrow of l.arrows) {
          for (const o of l.obstacles)
            expect(overlaps(arrow, o), `arrow ${JSON.stringify(arrow)} over ${o.name}`).toBe(false);
        }
        if (l.tag && l.body) {
          samples++;
          angles.add(Math.round(l.angle / (Math.PI / 2)));
          expect(
            overlaps(l.tag, l.body),
            `own tag ${JSON.stringify(l.tag)} over ${JSON.stringify(l.body)}`,
          ).toBe(false);
          expect(l.tag.bottom).toBeLessThanOrEqual(l.body.top + 0.5);
        }
        if (i === 12)
          await page.screenshot({ path: test.info().outputPath(`hud-${vp.width}x${vp.height}.png`) });
        await page.waitForTimeout(250);
      }
      await page.keyboard.up('KeyD');
      console.log(
        `${vp.name}: ${samples} tag samples (quarter turns seen: ${[...angles].join(',')}), ${arrowsSeen} arrow rects, no overlap`,
      );
      expect(samples).toBeGreaterThan(10);
      expect(arrowsSeen).toBeGreaterThan(0);

      // ⚙ opens and closes by tap (phone) or click; once closed it looks like it did before.
      const gear = page.getByRole('button', { name: 'Settings' });
      const look = () => gear.evaluate((el) => getComputedStyle(el).backgroundColor);
      const before = await look();
      if (vp.touch) await gear.tap();
      else await gear.click();
      await expect(gear).toHaveAttribute('aria-expanded', 'true');
      if (vp.touch) await gear.tap();
      else await gear.click();
      await expect(gear).toHaveAttribute('aria-expanded', 'false');
      if (!vp.touch) await page.mouse.move(vp.width / 2, vp.height / 2);
      expect(await look()).toBe(before);
      expect(await gear.evaluate((el) => el === document.activeElement)).toBe(false);
    });
  });
}
