import { defineProject } from 'vitest/config';

// Colyseus crashes Vitest's default forks pool: run in threads.
// Node-side modules resolve through the SSR conditions; `source` first so game-core runs from src.
export default defineProject({
  resolve: { conditions: ['source'] },
  ssr: { resolve: { conditions: ['source'] } },
  test: {
    include: ['src/**/*.test.ts', 'test/**/*.test.ts'],
    pool: 'threads',
    testTimeout: 30_000,
    hookTimeout: 30_000,
    // Rooms log joins and leaves at info; tests that spawn the CLI set their own level.
    env: { LOG_LEVEL: 'warn' },
  },
});
