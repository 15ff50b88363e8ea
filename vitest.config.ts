import { defineConfig } from 'vitest/config';

// One Vitest run over every package; each package's own vitest.config.ts sets its environment.
export default defineConfig({
  test: {
    projects: ['libs/*/vitest.config.ts', 'apps/*/vitest.config.ts', 'e2e/vitest.config.ts'],
  },
});
