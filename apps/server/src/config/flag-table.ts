/**
 * The CLI's flags as a Markdown table, made from the same definitions the parser and `--help` read,
 * so the hosting guide and this package's README cannot drift from them (test/docs-flags.test.ts
 * fails when they do, and rewrites them with UPDATE_FLAG_DOCS=1).
 */
import { FLAGS } from './server-config.js';

/** Start and end markers of the generated table in a Markdown file. */
export const FLAG_TABLE_START = '<!-- flags:start (generated from the CLI flag definitions; do not edit) -->';
export const FLAG_TABLE_END = '<!-- flags:end -->';

const cell = (text: string) => text.replace(/\|/g, '\\|').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/** Every flag: `| --flag | VARIABLE | meaning (range, default) |`. */
export function flagTable(): string {
  const rows = Object.entries(FLAGS).map(
    ([flag, spec]) => `| \`--${flag}\` | \`${spec.env}\` | ${cell(spec.description)} |`,
  );
  return ['| flag | variable | meaning (range, default) |', '| --- | --- | --- |', ...rows].join('\n');
}

/** `markdown` with the text between the markers replaced by {@link flagTable}; unchanged without markers. */
export function withFlagTable(markdown: string): string {
  const start = markdown.indexOf(FLAG_TABLE_START);
  const end = markdown.indexOf(FLAG_TABLE_END);
  if (start < 0 || end < start) return markdown;
  return `${markdown.slice(0, start + FLAG_TABLE_START.length)}\n${flagTable()}\n${markdown.slice(end)}`;
}
