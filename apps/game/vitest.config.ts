import react from '@vitejs/plugin-react';
import { defineProject } from 'vitest/config';

// Pure modules run in Node; component tests opt into jsdom with a `@vitest-environment jsdom` docblock.
export default defineProject({
  plugins: [react()],
  resolve: { conditions: ['source'] },
  test: {
    include: ['src/**/*.test.ts', 'src/**/*.test.tsx', 'test/**/*.test.ts'],
    environment: 'jsdom',
  },
});
