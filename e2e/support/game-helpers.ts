import type { Browser, BrowserContext, Page } from '@playwright/test';
import type { RunningServer } from './servers.js';

/** What `window.__game.state()` exposes that the tests read (structural copy of the store). */
export interface GameStateView {
  screen: 'lobby' | 'game';
  connection: string;
  lobbyMessage: string | null;
  self: { id: string | null; team: number; alive: boolean; health: number; respawnIn: number };
  round: { scores: [number, number]; phase: string; scoreLimit: number };
  players: Record<string, { name: string; team: number; kills: number; deaths: number }>;
}

/** Reads the client store through the test hook. */
export function gameState(page: Page): Promise<GameStateView> {
  return page.evaluate(() => {
    const hook = (window as unknown as { __game: { state(): unknown } }).__game;
    return JSON.parse(JSON.stringify(hook.state())) as GameStateView;
  });
}

/** Ids of the characters in the current frame, and the own one's position. */
export function frameCharacters(page: Page) {
  return page.evaluate(() => {
    const hook = (
      window as unknown as {
        __game: {
          frame(): {
            characters: { id: string; x: number; y: number; isSelf: boolean; health: number }[];
          } | null;
        };
      }
    ).__game;
    return (hook.frame()?.characters ?? []).map((c) => ({
      id: c.id,
      x: c.x,
      y: c.y,
      isSelf: c.isSelf,
      health: c.health,
    }));
  });
}

/**
 * Opens the landing page of the game served by `server`, with a name already typed and the
 * client's debug handle (`window.__game`, apps/game/src/debug/debug-handle.ts) turned on for every
 * page this `page` loads (invite links included).
 */
export async function openLobby(page: Page, server: RunningServer, name: string, query = ''): Promise<void> {
  await page.addInitScript((n) => {
    localStorage.setItem('decla.red/name', n);
    localStorage.setItem('decla.red/debug', '1');
  }, name);
  await page.goto(server.url(`/${query}`));
}

/**
 * Quick-plays from the landing page (or presses another lobby button, e.g. "Create private room")
 * and waits until the game drew frames with the own character.
 */
export async function quickPlay(page: Page, button = 'Quick play'): Promise<void> {
  await page.getByRole('button', { name: button }).click();
  await page.waitForFunction(
    () => {
      const hook = (
        window as unknown as {
          __game: {
            state(): { screen: string };
            stats: { frames: number };
            frame(): { characters: { isSelf: boolean }[] } | null;
          };
        }
      ).__game;
      return (
        hook.state().screen === 'game' &&
        hook.stats.frames > 2 &&
        (hook.frame()?.characters.some((c) => c.isSelf) ?? false)
      );
    },
    null,
    { timeout: 60_000 },
  );
}

/** A second player in its own browser context. */
export async function secondPlayer(
  browser: Browser,
  server: RunningServer,
  name: string,
): Promise<{ context: BrowserContext; page: Page }> {
  const context = await browser.newContext({ viewport: { width: 480, height: 320 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await openLobby(page, server, name);
  return { context, page };
}

/** Where a character is on the page (CSS px), or null when it is not in the frame. */
export function screenOf(page: Page, id: string): Promise<{ x: number; y: number } | null> {
  return page.evaluate((wanted) => {
    const hook = (
      window as unknown as {
        __game: {
          frame(): {
            view: { x: number; y: number; width: number; height: number };
            characters: { id: string; x: number; y: number; circles: { x: number; y: number }[] }[];
          } | null;
        };
      }
    ).__game;
    const frame = hook.frame();
    const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="world"]');
    const c = frame?.characters.find((ch) => ch.id === wanted);
    if (!frame || !canvas || !c) return null;
    const rect = canvas.getBoundingClientRect();
    const k = Math.max(rect.width / frame.view.width, rect.height / frame.view.height);
    const body = c.circles[0] ?? c;
    return {
      x: rect.left + rect.width / 2 + (body.x - frame.view.x) * k,
      y: rect.top + rect.height / 2 - (body.y - frame.view.y) * k,
    };
  }, id);
}

/** Render statistics and event counters of the page's client. */
export function clientStats(page: Page) {
  return page.evaluate(() => {
    const hook = (window as unknown as { __game: { stats: Record<string, unknown> } }).__game;
    const { frameTimes: _frames, ...rest } = hook.stats;
    return rest as {
      frames: number;
      shotsFired: number;
      hitsTaken: number;
      hitsLanded: number;
      statsSent: number;
    };
  });
}

/** Screen position (px inside the world canvas) of the first planet's centre, if on screen. */
export function planetScreenCentre(page: Page): Promise<{ x: number; y: number } | null> {
  return page.evaluate(() => {
    const hook = (
      window as unknown as {
        __game: {
          frame(): {
            view: { x: number; y: number; width: number; height: number };
            planets: { shape: { x: number; y: number } }[];
          } | null;
        };
      }
    ).__game;
    const frame = hook.frame();
    const canvas = document.querySelector<HTMLCanvasElement>('[data-testid="world"]');
    const planet = frame?.planets[0];
    if (!frame || !canvas || !planet) return null;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    const k = Math.max(w / frame.view.width, h / frame.view.height);
    const x = w / 2 + (planet.shape.x - frame.view.x) * k;
    const y = h / 2 - (planet.shape.y - frame.view.y) * k;
    return x >= 0 && y >= 0 && x < w && y < h ? { x, y } : null;
  });
}
