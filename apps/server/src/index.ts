/**
 * decla.red's authoritative game server: the Colyseus room, a ready server factory and the
 * configuration helpers. Host the room in your own Colyseus 0.18 server with
 * `defineRoom(GameRoom, options)` or use {@link createGameServer}.
 *
 * @packageDocumentation
 */

export { DEFAULT_OPS_CONFIG, type OpsConfig } from './config/ops-config.js';
export {
  ConfigError,
  DEFAULT_ROOM_OPTIONS,
  type GameRoomOptions,
  type ResolvedRoomOptions,
  ROOM_OPTION_RULES,
  resolveRoomOptions,
  worldSizeFor,
} from './config/room-options.js';
export { FLAGS, parseServerConfig, type ServerConfig, usage } from './config/server-config.js';
export {
  type InstalledRoutes,
  installRoutes,
  listRooms,
  type RoomListing,
  type RouteOptions,
} from './http/routes.js';
export {
  createLogger,
  type Logger,
  type LogOptions,
  serverLogger,
  setServerLogger,
} from './lifecycle/logger.js';
export { guardMatchmaking, type MatchmakingGuardOptions } from './lifecycle/matchmaking.js';
export { installProcessGuard } from './lifecycle/process-guard.js';
export { GameMetrics, gameMetrics } from './metrics/metrics.js';
export { GameRoom } from './room/GameRoom.js';
export type { RoomMetadata } from './room/metadata.js';
export { createGameServer, type GameServer, type GameServerOptions } from './server.js';
