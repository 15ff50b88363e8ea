import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { FLAG_TABLE_START, flagTable, withFlagTable } from '../src/config/flag-table.js';
import { FLAGS } from '../src/config/server-config.js';

const files = ['../README.md', '../../docs/src/guides/hosting.md'].map((path) =>
  fileURLToPath(new URL(path, import.meta.url)),
);

describe('flag tables in the docs', () => {
  // UPDATE_FLAG_DOCS=1 pnpm vitest run apps/server/test/docs-flags.test.ts rewrites them.
  for (const file of files) {
    it(`${file.split('/apps/')[1]} holds the table generated from the CLI's flags`, () => {
      const text = readFileSync(file, 'utf8');
      expect(text).toContain(FLAG_TABLE_START);
      const current = withFlagTable(text);
      if (process.env['UPDATE_FLAG_DOCS'] === '1' && current !== text) writeFileSync(file, current);
      expect(text, 'stale flag table: run with UPDATE_FLAG_DOCS=1').toBe(current);
    });
  }

  it('lists every flag once, pipes escaped', () => {
    const table = flagTable();
    for (const flag of Object.keys(FLAGS)) expect(table).toContain(`| \`--${flag}\` |`);
    expect(table.split('\n')).toHaveLength(Object.keys(FLAGS).length + 2);
    expect(table).toContain('json\\|pretty');
  });
});
