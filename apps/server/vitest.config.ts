import { defineProject } from 'vitest/config';

// Colyseus crashes Vitest's default forks pool: run in threads.
export default defineProject({
  resolve: { conditions: ['source'] },
  test: {
    include: ['src/**/*.test.ts', 'test/**/*.test.ts'],
    pool: 'threads',
    testTimeout: 30_000,
    hookTimeout: 30_000,
  },
});
