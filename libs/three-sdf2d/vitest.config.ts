import { defineProject } from 'vitest/config';

export default defineProject({
  resolve: { conditions: ['source'] },
  test: {
    include: ['src/**/*.test.ts', 'src/**/*.test.tsx', 'test/**/*.test.ts', 'test/**/*.test.tsx'],
    // Property tests sample thousands of exact distances: seconds on a loaded 2-core machine, so
    // vitest's 5 s default turned load into failures. Simulated clocks keep the timing tests exact.
    testTimeout: 60_000,
  },
});
