import { test as base, expect, type Page } from '@playwright/test';
import { type RunningServer, startGameServer, startPreview } from './servers.js';

/** Options a test file can set with `test.use({...})`. */
export interface HarnessOptions {
  /** Console errors matching one of these are expected and do not fail the test. */
  allowedConsoleErrors: RegExp[];
}

/** Worker-scoped options (`test.use({ gameServerArgs: [...] })` at the top of a file). */
export interface HarnessWorkerOptions {
  /** Extra CLI flags for the game server fixture. */
  gameServerArgs: string[];
}

interface TestFixtures {
  /** Collects console errors and page errors; the test fails if any unexpected one appeared. */
  consoleGuard: string[];
}

interface WorkerFixtures {
  /** The built e2e pages, served by Vite preview on a free port (one per worker). */
  preview: RunningServer;
  /** The built game server (apps/server/dist/cli.js) on a free port (one per worker). */
  gameServer: RunningServer;
}

export const test = base.extend<TestFixtures & HarnessOptions, WorkerFixtures & HarnessWorkerOptions>({
  allowedConsoleErrors: [[], { option: true }],
  gameServerArgs: [[], { option: true, scope: 'worker' }],
  preview: [
    // biome-ignore lint/correctness/noEmptyPattern: Playwright requires the fixtures argument.
    async ({}, use) => {
      const server = await startPreview();
      await use(server);
      await server.stop();
    },
    { scope: 'worker' },
  ],
  gameServer: [
    async ({ gameServerArgs }, use) => {
      const server = await startGameServer(gameServerArgs);
      await use(server);
      await server.stop();
    },
    { scope: 'worker' },
  ],
  consoleGuard: [
    async ({ page, allowedConsoleErrors }, use) => {
      const errors: string[] = [];
      const allowed = (text: string) => allowedConsoleErrors.some((re) => re.test(text));
      page.on('console', (message) => {
        // Browsers ask for /favicon.ico on their own; its 404 says nothing about the page.
        if (message.location().url.endsWith('/favicon.ico')) return;
        if (message.type() === 'error' && !allowed(message.text())) errors.push(message.text());
      });
      page.on('pageerror', (error) => {
        if (!allowed(String(error))) errors.push(`pageerror: ${error.stack ?? error.message}`);
      });
      await use(errors);
      expect(errors, 'unexpected console errors').toEqual([]);
    },
    { auto: true },
  ],
});

export { expect };

/** Waits until the page says it has drawn: `window.__ready === true` (or a `ready` event set it). */
export async function waitForReady(page: Page, timeout = 60_000): Promise<void> {
  await page.waitForFunction(() => (window as unknown as { __ready?: boolean }).__ready === true, null, {
    timeout,
  });
}
