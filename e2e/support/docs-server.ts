import { resolve } from 'node:path';
import { preview } from 'vite';
import { test as base } from './fixtures.js';
import { type RunningServer, workspaceRoot } from './servers.js';

/**
 * Serves the built docs (`apps/docs/dist`, from `pnpm --filter @decla-red/docs build`) under
 * `/docs/` on a free 127.0.0.1 port, the same path the game server uses. No config file: the
 * docs' Vite plugins are only needed to build, not to serve. `DOCS_DIST` serves another build.
 */
export async function startDocsPreview(): Promise<RunningServer> {
  const server = await preview({
    configFile: false,
    root: resolve(workspaceRoot, 'apps/docs'),
    base: '/docs/',
    logLevel: 'error',
    build: { outDir: process.env['DOCS_DIST'] ?? resolve(workspaceRoot, 'apps/docs/dist') },
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
  const address = server.httpServer.address();
  if (address === null || typeof address === 'string') throw new Error('e2e: docs preview has no port');
  const baseUrl = `http://127.0.0.1:${address.port}/docs/`;
  return {
    baseUrl,
    url: (path = '') => new URL(path.replace(/^\//, ''), baseUrl).href,
    stop: async () => {
      await server.close();
    },
  };
}

/** The harness `test` (console guard included) plus a worker-scoped `docs` preview server. */
export const test = base.extend<object, { docs: RunningServer }>({
  docs: [
    // biome-ignore lint/correctness/noEmptyPattern: Playwright requires the fixtures argument.
    async ({}, use) => {
      const server = await startDocsPreview();
      await use(server);
      await server.stop();
    },
    { scope: 'worker' },
  ],
});

export { expect, waitForReady } from './fixtures.js';
