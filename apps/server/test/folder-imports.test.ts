import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';

const SRC = resolve(dirname(fileURLToPath(import.meta.url)), '../src');

/** The top folder of `file` under src (files directly in src count as the folder '.'). */
function folderOf(file: string): string {
  const parts = relative(SRC, file).split(/[\\/]/);
  return parts.length > 1 ? (parts[0] ?? '.') : '.';
}

function sources(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => {
    const path = join(dir, e.name);
    if (e.isDirectory()) return sources(path);
    return e.name.endsWith('.ts') && !e.name.endsWith('.test.ts') ? [path] : [];
  });
}

/** Folder → folders its files import (relative imports, type-only ones included). */
function folderGraph(): Map<string, Set<string>> {
  const graph = new Map<string, Set<string>>();
  for (const file of sources(SRC)) {
    const from = folderOf(file);
    const targets = graph.get(from) ?? new Set<string>();
    graph.set(from, targets);
    for (const match of readFileSync(file, 'utf8').matchAll(/from\s+'(\.{1,2}\/[^']+)'/g)) {
      const to = folderOf(resolve(dirname(file), match[1] ?? ''));
      if (to !== from) targets.add(to);
    }
  }
  return graph;
}

describe('server source folders', () => {
  it('import one way: no folder reaches back to a folder that imports it', () => {
    const graph = folderGraph();
    // The composition root (src/*.ts: server, index, cli) may import every folder; below it, none cycles.
    graph.delete('.');
    const cycles: string[] = [];
    const walk = (node: string, path: string[]) => {
      for (const next of graph.get(node) ?? []) {
        if (next === '.') cycles.push([...path, node, '.'].join(' → '));
        else if (path.includes(next) || next === node) cycles.push([...path, node, next].join(' → '));
        else if (!path.includes(node)) walk(next, [...path, node]);
      }
    };
    for (const node of graph.keys()) walk(node, []);
    expect(graph.get('room')).toBeDefined();
    expect(cycles).toEqual([]);
  });
});
