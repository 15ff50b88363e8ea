#!/usr/bin/env node
/**
 * `decla-red-server`: the game client at `/`, the docs at `/docs/` and the Colyseus endpoint on one
 * port, with in-memory matchmaking (or Redis with REDIS_URL) and bots so a lone player has a game.
 */
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { ConfigError } from './config/room-options.js';
import { parseServerConfig, usage } from './config/server-config.js';
import { staticRoots } from './http/static.js';
import { createGameServer } from './server.js';

/** Asks the OS for a free port (needed up front when Redis must hand our address to others). */
function freePort(host: string): Promise<number> {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, host, () => {
      const address = probe.address();
      const port = typeof address === 'object' && address ? address.port : 0;
      probe.close(() => resolve(port));
    });
  });
}

async function main(argv: string[]): Promise<void> {
  if (argv.includes('--help') || argv.includes('-h')) {
    console.log(usage());
    return;
  }
  const config = parseServerConfig(argv, process.env);
  const gameDir = process.env['GAME_DIR'] ?? staticRoots.game;
  const docsDir = process.env['DOCS_DIR'] ?? staticRoots.docs;
  let port = config.port;
  if (config.redisUrl && port === 0) port = await freePort(config.host);
  const game = createGameServer({
    room: config.room,
    redisUrl: config.redisUrl,
    ...(config.redisUrl ? { publicAddress: config.publicAddress ?? `${config.host}:${port}` } : {}),
    gameDir,
    docsDir,
    handleSignals: true,
  });
  const { url } = await game.listen(port, config.host);
  for (let i = 0; i < config.initialRooms; i++) await game.openRoom();
  if (!existsSync(gameDir)) console.warn(`decla.red: no built game at ${gameDir} (run pnpm -r build)`);
  console.log(`decla.red server "${config.room.name}" ready${config.redisUrl ? ' (Redis matchmaking)' : ''}`);
  console.log(`  play:    ${url}/`);
  console.log(`  docs:    ${url}/docs/`);
  console.log(`  lobby:   ${url}/rooms   health: ${url}/health   metrics: ${url}/metrics`);
  console.log(`listening on ${url}`);
}

main(process.argv.slice(2)).catch((error: unknown) => {
  if (error instanceof ConfigError) {
    console.error(`${error.message}\n\n${usage()}`);
    process.exit(2);
  }
  console.error('decla.red server failed to start:', error);
  process.exit(1);
});
