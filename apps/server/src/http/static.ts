import { createReadStream, existsSync, statSync } from 'node:fs';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = fileURLToPath(new URL('.', import.meta.url));
/** Built client folders, resolved from the workspace layout (apps/server/{src,dist}/http → apps/*). */
export const staticRoots = {
  game: resolve(here, '../../../game/dist'),
  docs: resolve(here, '../../../docs/dist'),
};

const types: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.wasm': 'application/wasm',
  '.txt': 'text/plain; charset=utf-8',
};

/**
 * Resolves a request path inside `root`, refusing anything that escapes it or tries to: `..`
 * segments, backslashes, NUL, and anything still percent-encoded after one decoding (double
 * encoding). The prefix check ends at a separator, so `/root-x` is not inside `/root`.
 */
export function resolveInside(root: string, urlPath: string): string | null {
  const decoded = decodeURIComponent(urlPath.split('?')[0] ?? '/');
  if (/[%\\\0]/.test(decoded) || decoded.split('/').includes('..')) return null;
  const base = normalize(root);
  const candidate = normalize(join(base, decoded));
  if (candidate !== base && !candidate.startsWith(base.endsWith(sep) ? base : base + sep)) return null;
  if (existsSync(candidate) && statSync(candidate).isDirectory()) return join(candidate, 'index.html');
  return candidate;
}

/** Serves the docs under `/docs/` and the game everywhere else (single-page fallback to index.html). */
export function serveStatic(
  req: IncomingMessage,
  res: ServerResponse,
  roots: { game: string; docs: string } = staticRoots,
): void {
  const url = req.url ?? '/';
  const [root, path] = url.startsWith('/docs')
    ? [roots.docs, url.slice('/docs'.length) || '/']
    : [roots.game, url];
  let file: string | null;
  try {
    file = resolveInside(root, path);
  } catch {
    file = null;
  }
  if (file === null) {
    res.writeHead(404, { 'content-type': 'application/json' }).end('{"error":"not found"}');
    return;
  }
  if (!existsSync(file)) file = join(root, 'index.html');
  if (!existsSync(file)) {
    res.writeHead(404, { 'content-type': 'text/plain' }).end('not built: run ./run start');
    return;
  }
  res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' });
  createReadStream(file)
    .on('error', () => res.destroy())
    .pipe(res);
}
