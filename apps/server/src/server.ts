import type { AddressInfo } from 'node:net';
import { LobbyRoom, matchMaker, type Presence, Server } from '@colyseus/core';
import { RedisDriver } from '@colyseus/redis-driver';
import { RedisPresence } from '@colyseus/redis-presence';
import { WebSocketTransport } from '@colyseus/ws-transport';
import { ROOM_NAME } from '@decla-red/game-core';
import { type GameRoomOptions, resolveRoomOptions } from './config/room-options.js';
import { installRoutes } from './http/routes.js';
import { GameRoom } from './room/GameRoom.js';

/** Options of {@link createGameServer}. */
export interface GameServerOptions {
  /** Options of every game room (validated; throws `ConfigError`). */
  room?: GameRoomOptions;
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
  /** Install SIGINT/SIGTERM handlers that shut the server down gracefully. @defaultValue false */
  handleSignals?: boolean;
}

/** A game server built by {@link createGameServer}. */
export interface GameServer {
  /** The Colyseus server, with `decla.red` and `lobby` rooms defined. */
  readonly server: Server;
  /** Binds the port (0 = any free one) and resolves with the real address. */
  listen(port: number, host?: string): Promise<{ port: number; host: string; url: string }>;
  /** Creates a game room in this process (the lobby should never be empty). */
  openRoom(): Promise<string>;
  /** Disconnects everyone and closes the port. */
  close(): Promise<void>;
}

/**
 * Builds a Colyseus server hosting decla.red: the `decla.red` game room (realtime-listed), a
 * `lobby` LobbyRoom, and the HTTP routes (`/health`, `/state`, `/rooms`, `/rooms/stream`,
 * `/metrics`, the static game and docs). In-memory presence unless `redisUrl` is given.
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
  const redisUrl = options.redisUrl ?? null;
  const presence: Presence | undefined = redisUrl ? new RedisPresence(redisUrl) : undefined;
  const server = new Server({
    transport: new WebSocketTransport(),
    ...(presence ? { presence } : {}),
    ...(redisUrl ? { driver: new RedisDriver(redisUrl) } : {}),
    // The matchmaker reads the public address once, at construction: callers that use Redis and
    // port 0 must pick the port first (the CLI does).
    ...(options.publicAddress ? { publicAddress: options.publicAddress } : {}),
    greet: options.greet ?? false,
    gracefullyShutdown: options.handleSignals ?? false,
    express: (app) =>
      installRoutes(app, {
        gameDir: options.gameDir ?? null,
        docsDir: options.docsDir ?? null,
        serverName: room.name,
      }),
  });
  server.define(ROOM_NAME, GameRoom, room).enableRealtimeListing();
  server.define('lobby', LobbyRoom);

  return {
    server,
    async listen(port, host = '127.0.0.1') {
      await server.listen(port, host);
      const address = server.transport.server?.address() as AddressInfo | null;
      const realPort = address?.port ?? port;
      return { port: realPort, host, url: `http://${host}:${realPort}` };
    },
    async openRoom() {
      // Created here, not wherever the driver would pick, and kept open while empty.
      const created = await matchMaker.handleCreateRoom(ROOM_NAME, {});
      const local = matchMaker.getLocalRoomById(created.roomId);
      if (local) local.autoDispose = false;
      return created.roomId;
    },
    async close() {
      await server.gracefullyShutdown(false);
    },
  };
}
