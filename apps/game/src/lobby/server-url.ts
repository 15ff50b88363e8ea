/**
 * Where the game server is: `?server=` in the page URL (tests, sharing a link), then the dev
 * server's `VITE_SERVER_URL` (set by scripts/dev.mjs), else the page's own origin (production, where
 * the server serves this client).
 */
export function resolveServerUrl(pageUrl: string, envUrl: string | undefined): string {
  const page = new URL(pageUrl);
  const fromQuery = page.searchParams.get('server');
  const chosen = fromQuery || envUrl || page.origin;
  return chosen.replace(/\/+$/, '');
}
