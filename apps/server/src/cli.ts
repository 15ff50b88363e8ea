#!/usr/bin/env node
/**
 * `decla-red-server`: the game client at `/`, the docs at `/docs/` and the Colyseus endpoint on one
 * port, with in-memory matchmaking (or Redis with REDIS_URL) and bots so a lone player has a game.
 * Logs JSON lines (pretty in a terminal), survives failing rooms and Redis outages, and drains on
 * SIGTERM/SIGINT.
 */
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { ConfigError } from './config/room-options.js';
import { parseServerConfig, usage } from './config/server-config.js';
import { staticRoots } from './http/static.js';
import { asError, createLogger, serverLogger, setServerLogger } from './lifecycle/logger.js';
import { installProcessGuard } from './lifecycle/process-guard.js';
import { exitOnSignals } from './lifecycle/shutdown.js';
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
  const logger = createLogger({
    level: config.ops.logLevel,
    ...(config.ops.logFormat ? { format: config.ops.logFormat } : {}),
  });
  setServerLogger(logger);
  installProcessGuard(logger);
  if (argv.some((arg) => arg === '--metrics-token' || arg.startsWith('--metrics-token='))) {
    // Every local user can read a process's arguments (ps, /proc/<pid>/cmdline).
    logger.warn('--metrics-token shows in ps; set METRICS_TOKEN or --metrics-token-file instead');
  }
  const gameDir = process.env['GAME_DIR'] ?? staticRoots.game;
  const docsDir = process.env['DOCS_DIR'] ?? staticRoots.docs;
  let port = config.port;
  if (config.redisUrl && port === 0) port = await freePort(config.host);
  const game = createGameServer({
    room: config.room,
    ops: config.ops,
    redisUrl: config.redisUrl,
    ...(config.redisUrl ? { publicAddress: config.publicAddress ?? `${config.host}:${port}` } : {}),
    gameDir,
    docsDir,
    logger,
  });
  exitOnSignals(() => game.close(), logger);
  const { url } = await game.listen(port, config.host);
  for (let i = 0; i < config.initialRooms; i++) await game.openRoom();
  if (!existsSync(gameDir)) logger.warn({ gameDir }, 'no built game (run pnpm -r build)');
  logger.info(
    {
      server: config.room.name,
      redis: config.redisUrl !== null,
      play: `${url}/`,
      docs: `${url}/docs/`,
      lobby: `${url}/rooms`,
      health: `${url}/health`,
      metrics: `${url}/metrics`,
    },
    `decla.red server ready: listening on ${url}`,
  );
}

main(process.argv.slice(2)).catch((error: unknown) => {
  if (error instanceof ConfigError) {
    console.error(`${error.message}\n\n${usage()}`);
    process.exit(2);
  }
  serverLogger().fatal({ err: asError(error) }, 'decla.red server failed to start');
  process.exit(1);
});
