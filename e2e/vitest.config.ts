import { defineProject } from 'vitest/config';

// Node-side tests of the e2e package (packaging); browser tests are Playwright's (tests/*.spec.ts).
export default defineProject({
  test: { name: 'packaging', include: ['pack/**/*.test.ts'], testTimeout: 240_000, hookTimeout: 240_000 },
});
