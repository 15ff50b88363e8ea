import { defineProject } from 'vitest/config';

export default defineProject({
  // `module` first: @react-three/test-renderer has no `exports` map and its CommonJS main would load a
  // second (CommonJS) copy of three next to the ESM one that fiber uses.
  resolve: { conditions: ['source'], mainFields: ['module', 'main'] },
  test: {
    environment: 'jsdom',
    include: ['src/**/*.test.ts', 'src/**/*.test.tsx', 'test/**/*.test.ts', 'test/**/*.test.tsx'],
    setupFiles: ['test/setup.ts'],
    server: { deps: { inline: ['@react-three/test-renderer'] } },
  },
});
