import { type AuthContext, ErrorCode, matchMaker, ServerError } from '@colyseus/core';
import { type Logger, serverLogger } from './logger.js';

/** HTTP status of refusals the client may retry shortly (Redis away, shutting down, server full). */
export const UNAVAILABLE = 503;

/** Options of {@link guardMatchmaking}. */
export interface MatchmakingGuardOptions {
  /** Why no seat can be handed out now (shutting down, Redis away), or null. */
  unavailable?: () => string | null;
  /** Matchmaking methods clients may call. @defaultValue joinOrCreate, join, joinById, reconnect */
  allowedMethods?: readonly string[];
  /** Keys of the client's options the rooms may see, per room name; others are dropped. */
  clientOptionKeys?: Readonly<Record<string, readonly string[]>>;
  /**
   * Rooms a player may open privately: `joinOrCreate` with `private: true` creates a new room of
   * that name (which reads `private` in `onCreate` and calls `setPrivate`, see room/room-limit.ts)
   * instead of matching. Elsewhere `private` is dropped. @defaultValue none
   */
  privateRooms?: readonly string[];
  logger?: Logger;
}

type Invoke = typeof matchMaker.controller.invokeMethod;

/**
 * Puts the server's rules in front of Colyseus' matchmaking route (`POST /matchmake/:method/:room`):
 * clients cannot `create` rooms (rooms open through `joinOrCreate` when every room is full, within
 * the room limit), only declared option keys reach a room, and while the server cannot hand out a
 * working seat (Redis unreachable, shutting down) joins get a clear 503 instead of a driver error.
 * Every refusal is logged. Returns the function that removes the guard.
 *
 * @example
 * ```ts
 * guardMatchmaking({ clientOptionKeys: { 'decla.red': ['playerName'] } });
 * ```
 */
export function guardMatchmaking(options: MatchmakingGuardOptions = {}): () => void {
  const controller = matchMaker.controller;
  const original: Invoke = controller.invokeMethod;
  const allowed = new Set(options.allowedMethods ?? ['joinOrCreate', 'join', 'joinById', 'reconnect']);
  const log = (options.logger ?? serverLogger()).child({ component: 'matchmaking' });
  const unavailable = options.unavailable ?? (() => null);
  const privateRooms = new Set(options.privateRooms ?? []);

  const refuse = (code: number, message: string, detail: object): never => {
    log.warn({ ...detail, code, reason: message }, 'matchmaking refused');
    throw new ServerError(code, message);
  };

  const guarded: Invoke = async function (
    this: typeof controller,
    method: string,
    roomName: string,
    clientOptions: matchMaker.ClientOptions = {},
    authContext?: AuthContext,
  ) {
    const detail = { method, roomName: String(roomName).slice(0, 40) };
    if (!allowed.has(method)) {
      refuse(
        ErrorCode.MATCHMAKE_NO_HANDLER,
        `"${method}" is not offered: rooms are opened by the server, use joinOrCreate`,
        detail,
      );
    }
    const before = unavailable();
    if (before) refuse(UNAVAILABLE, `matchmaking unavailable: ${before}; try again in a few seconds`, detail);
    const keys = options.clientOptionKeys?.[roomName];
    const source = (
      typeof clientOptions === 'object' && clientOptions !== null ? clientOptions : {}
    ) as Record<string, unknown>;
    const opensPrivate = method === 'joinOrCreate' && source.private === true && privateRooms.has(roomName);
    // Asked for privacy where none is offered: say so rather than seat them in a public room.
    if (method === 'joinOrCreate' && source.private === true && !opensPrivate) {
      refuse(ErrorCode.MATCHMAKE_NO_HANDLER, 'private rooms are not offered on this server', detail);
    }
    let forwarded: matchMaker.ClientOptions = clientOptions;
    if (keys && method !== 'reconnect') {
      forwarded = Object.fromEntries(keys.filter((key) => key in source).map((key) => [key, source[key]]));
    }
    // `private` only ever reaches a room that this very call creates.
    if (method !== 'reconnect') {
      const { private: _dropped, ...rest } = forwarded as Record<string, unknown>;
      forwarded = opensPrivate ? { ...rest, private: true } : rest;
    }
    try {
      if (opensPrivate) log.info(detail, 'private room requested');
      return await original.call(this, opensPrivate ? 'create' : method, roomName, forwarded, authContext);
    } catch (error) {
      // A driver failure mid-call surfaces as ioredis' own words; say what it means instead.
      const after = unavailable();
      if (after) refuse(UNAVAILABLE, `matchmaking unavailable: ${after}; try again in a few seconds`, detail);
      const message = error instanceof Error ? error.message : String(error);
      log.info({ ...detail, reason: message }, 'matchmaking failed');
      throw error;
    }
  };
  controller.invokeMethod = guarded;
  return () => {
    if (controller.invokeMethod === guarded) controller.invokeMethod = original;
  };
}
