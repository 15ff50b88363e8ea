/**
 * decla.red's authoritative game server: the Colyseus room, a ready server factory and the
 * configuration helpers. Host the room in your own Colyseus 0.18 server with
 * `defineRoom(GameRoom, options)` or use {@link createGameServer}.
 *
 * @packageDocumentation
 */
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
export { GameMetrics, gameMetrics } from './http/metrics.js';
export { installRoutes, listRooms, type RoomListing, type RouteOptions } from './http/routes.js';
export { GameRoom } from './room/GameRoom.js';
export type { RoomMetadata } from './room/metadata.js';
export { createGameServer, type GameServer, type GameServerOptions } from './server.js';
