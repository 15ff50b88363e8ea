import type { AddressInfo } from 'node:net';
import { LobbyRoom, LocalDriver, matchMaker, Server } from '@colyseus/core';
import { WebSocketTransport } from '@colyseus/ws-transport';
import { ROOM_NAME } from '@decla-red/game-core';
import { DEFAULT_OPS_CONFIG, type OpsConfig } from './config/ops-config.js';
import { type GameRoomOptions, resolveRoomOptions } from './config/room-options.js';
import { type InstalledRoutes, installRoutes } from './http/routes.js';
import { SocketLimiter } from './http/socket-limit.js';
import { colyseusLogger, type Logger, serverLogger } from './lifecycle/logger.js';
import { guardMatchmaking } from './lifecycle/matchmaking.js';
import { RedisBackend } from './lifecycle/redis.js';
import { OutageWrites } from './lifecycle/redis-writes.js';
import { LocalRooms } from './lifecycle/rooms-registry.js';
import { AddressBudget } from './limits/address-budget.js';
import { installMatchmakeGate } from './limits/matchmake-gate.js';
import { GameRoom } from './room/GameRoom.js';
import { limitedGameRoom, RoomLimit } from './room/room-limit.js';

/** Options of {@link createGameServer}. */
export interface GameServerOptions {
  /** Options of every game room (validated; throws `ConfigError`). */
  room?: GameRoomOptions;
  /** Limits, logging and shutdown settings. @defaultValue {@link DEFAULT_OPS_CONFIG} */
  ops?: Partial<OpsConfig>;
  /** Share matchmaking with other processes through Redis. @defaultValue null (in memory) */
  redisUrl?: string | null;
  /**
   * Address other processes hand to clients for rooms hosted here (`host:port`), needed with Redis.
   * Required with Redis when clients should reach rooms of this process through another one.
   */
  publicAddress?: string;
  /** Built game client to serve at `/`. @defaultValue null */
  gameDir?: string | null;
  /** Built docs to serve at `/docs/`. @defaultValue null */
  docsDir?: string | null;
  /** Print Colyseus' greeting banner. @defaultValue false */
  greet?: boolean;
  /** Where the server logs. @defaultValue the process-wide {@link serverLogger} */
  logger?: Logger;
}

/** A game server built by {@link createGameServer}. */
export interface GameServer {
  /** The Colyseus server, with `decla.red` and `lobby` rooms defined. */
  readonly server: Server;
  /** The limits in force. */
  readonly ops: Readonly<OpsConfig>;
  /** What each client address holds against its budgets (read-only use: tests, metrics). */
  readonly budget: AddressBudget;
  /** Why the server is degraded right now (Redis lost, shutting down), or null. */
  problem(): string | null;
  /** Binds the port (0 = any free one) and resolves with the real address. */
  listen(port: number, host?: string): Promise<{ port: number; host: string; url: string }>;
  /** Creates a game room in this process (the lobby should never be empty). */
  openRoom(): Promise<string>;
  /**
   * Graceful shutdown: refuses new seats, ends the room streams, tells every player "server
   * restarting" and closes the rooms (4001). Resolves when done or after `drainSeconds`, with
   * whether everything closed in time. Never rejects.
   */
  close(): Promise<boolean>;
}

/**
 * Builds a Colyseus server hosting decla.red: the `decla.red` game room (realtime-listed), a
 * `lobby` LobbyRoom, and the HTTP routes (`/health`, `/state`, `/rooms`, `/rooms/stream`,
 * `/metrics`, the static game and docs), with the abuse limits of {@link OpsConfig}. In-memory
 * presence unless `redisUrl` is given; then losing Redis degrades matchmaking, never the rooms.
 *
 * @example
 * ```ts
 * const game = createGameServer({ room: { botCount: 8 }, gameDir: 'apps/game/dist' });
 * const { url } = await game.listen(3000, '127.0.0.1');
 * await game.openRoom();
 * console.log(`listening on ${url}`);
 * ```
 */
export function createGameServer(options: GameServerOptions = {}): GameServer {
  const room = resolveRoomOptions(options.room ?? {});
  const ops: OpsConfig = { ...DEFAULT_OPS_CONFIG, ...options.ops };
  const logger = options.logger ?? serverLogger();
  const redisUrl = options.redisUrl ?? null;
  const backend = redisUrl ? new RedisBackend(redisUrl, logger) : null;
  const budget = new AddressBudget({
    maxSeats: ops.maxSocketsPerIp,
    matchmakeRate: ops.matchmakeRate,
    matchmakeBurst: ops.matchmakeBurst,
    maxPrivateRooms: ops.maxPrivateRoomsPerIp,
    maxStreams: ops.maxStreamsPerIp,
    // Colyseus drops the seat after seatReservationSeconds; a little slack covers a slow connect.
    reservationSeconds: ops.seatReservationSeconds + 1,
  });
  const limiter = new SocketLimiter(budget, ops.trustProxy, logger);
  let ungate: (() => void) | undefined;
  const local = new LocalRooms();
  let draining = false;
  let routes: InstalledRoutes | undefined;
  const problem = () => (draining ? 'server restarting' : (backend?.problem ?? null));

  const server = new Server({
    transport: new WebSocketTransport({ verifyClient: limiter.verifyClient }),
    // Without Redis too: a failed listing write is logged, never left to stop a dispose or leave.
    ...(backend
      ? { presence: backend.presence, driver: backend.driver }
      : { driver: new OutageWrites(() => false, logger).proxy(new LocalDriver()) }),
    // The matchmaker reads the public address once, at construction: callers that use Redis and
    // port 0 must pick the port first (the CLI does).
    ...(options.publicAddress ? { publicAddress: options.publicAddress } : {}),
    greet: options.greet ?? false,
    // Colyseus' own handlers would stop the whole process on one room's uncaught exception; the
    // CLI installs lifecycle/process-guard.ts and lifecycle/shutdown.ts instead.
    gracefullyShutdown: false,
    logger: colyseusLogger(logger),
    express: (app) => {
      routes = installRoutes(app, {
        gameDir: options.gameDir ?? null,
        docsDir: options.docsDir ?? null,
        serverName: room.name,
        maxStreams: ops.maxStreams,
        metricsToken: ops.metricsToken,
        budget,
        trustProxy: ops.trustProxy,
        problem,
      });
    },
  });
  const seatSeconds = ops.seatReservationSeconds;
  const GameRoomHere = limitedGameRoom(
    new RoomLimit(ops.maxRooms, Math.min(ops.maxPrivateRooms, ops.maxRooms)),
    seatSeconds,
  );
  local.track(server.define(ROOM_NAME, GameRoomHere, room).enableRealtimeListing());
  server.define(
    'lobby',
    class Lobby extends LobbyRoom {
      override seatReservationTimeout = seatSeconds;
    },
  );
  const unguard = guardMatchmaking({
    unavailable: problem,
    clientOptionKeys: { [ROOM_NAME]: ['playerName'], lobby: [] },
    privateRooms: ops.maxPrivateRooms > 0 ? [ROOM_NAME] : [],
    logger,
  });
  // After an outage: write our listings back, retrying a few times if Redis is still flaky.
  const reRegister = async (attempt: number): Promise<void> => {
    if (draining || (await local.reRegister(logger, backend?.rawDriver)) || attempt >= 5) return;
    setTimeout(() => void reRegister(attempt + 1), 1000).unref();
  };
  backend?.on('recovered', () => void reRegister(0));

  let closing: Promise<boolean> | undefined;
  return {
    server,
    ops,
    budget,
    problem,
    async listen(port, host = '127.0.0.1') {
      // Fail early and clearly when Redis is not there at start (later outages only degrade).
      await backend?.ready();
      await server.listen(port, host);
      const http = server.transport.server;
      // After listen: Colyseus binds its matchmaking route to the HTTP server there.
      if (http) ungate = installMatchmakeGate(http, budget, ops.trustProxy, logger);
      const address = http?.address() as AddressInfo | null;
      const realPort = address?.port ?? port;
      logger.info(
        { port: realPort, host, redis: redisUrl !== null, ops: { ...ops, metricsToken: undefined } },
        'listening',
      );
      return { port: realPort, host, url: `http://${host}:${realPort}` };
    },
    async openRoom() {
      // Created here, not wherever the driver would pick, and kept open while empty.
      const created = await matchMaker.handleCreateRoom(ROOM_NAME, {});
      const opened = matchMaker.getLocalRoomById(created.roomId);
      if (opened) opened.autoDispose = false;
      return created.roomId;
    },
    close() {
      closing ??= (async () => {
        draining = true;
        GameRoom.shutdownNotice = { reason: 'server restarting', drainSeconds: ops.drainSeconds };
        routes?.feed.close();
        const started = Date.now();
        const done = server.gracefullyShutdown(false).then(
          () => true,
          () => false,
        );
        let timer: NodeJS.Timeout | undefined;
        const timeout = new Promise<boolean>((resolve) => {
          timer = setTimeout(() => resolve(false), ops.drainSeconds * 1000);
        });
        const inTime = await Promise.race([done, timeout]);
        clearTimeout(timer);
        backend?.close();
        ungate?.();
        budget.close();
        unguard();
        logger.info({ inTime, ms: Date.now() - started }, inTime ? 'shut down' : 'drain time over');
        return inTime;
      })();
      return closing;
    },
  };
}
