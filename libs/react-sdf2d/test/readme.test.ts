import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { expect, test } from 'vitest';

// The README's complete example is the browser-tested page; this keeps the two identical.
test('README "Complete example" equals e2e/pages/react-readme/main.tsx', () => {
  const root = resolve(import.meta.dirname, '..');
  const readme = readFileSync(resolve(root, 'README.md'), 'utf8');
  const section = readme.slice(readme.indexOf('## Complete example'));
  const block = /```tsx\n([\s\S]*?)```/.exec(section)?.[1];
  const page = readFileSync(resolve(root, '../../e2e/pages/react-readme/main.tsx'), 'utf8');
  expect(block).toBe(page);
});
