import { matchMaker } from '@colyseus/core';
import type { GameRoomOptions } from '../config/room-options.js';

/**
 * The options a room was defined with (`define(name, GameRoom, options)` / `defineRoom`), never the
 * client's: Colyseus hands `onCreate` the client's join options merged under the server's, so a
 * client could otherwise pick any key the host left out (physics rate, bot count, lobby name).
 * A room constructed by hand (no registered name) keeps what it was given.
 */
export function serverSideOptions(roomName: string | undefined, given: GameRoomOptions): GameRoomOptions {
  if (!roomName) return given;
  let handler: { options?: unknown } | undefined;
  try {
    handler = matchMaker.getHandler(roomName);
  } catch {
    return given;
  }
  const options = handler?.options;
  return typeof options === 'object' && options !== null ? (options as GameRoomOptions) : {};
}
