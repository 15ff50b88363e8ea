import { ServerError } from '@colyseus/core';
import type { GameRoomOptions } from '../config/room-options.js';
import { serverLogger } from '../lifecycle/logger.js';
import { GameRoom } from './GameRoom.js';

/** How many game rooms (and of them, private ones) this process hosts, against its limits. */
export class RoomLimit {
  count = 0;
  privateCount = 0;
  constructor(
    public max: number,
    public maxPrivate = 0,
  ) {}
}

/** True when the (merged) create options ask for a private room; only the matchmaking guard sets it. */
function wantsPrivate(options: GameRoomOptions): boolean {
  return (options as { private?: unknown }).private === true;
}

/**
 * GameRoom counted against `limit`: creating one more than `limit.max` in this process fails
 * with a 503 "server full" (so `joinOrCreate` answers that when every room is full), whoever
 * asked for it. The count is taken synchronously in `onCreate`, so concurrent requests cannot
 * overshoot it. Seats reserved and never used expire after `seatReservationSeconds`.
 *
 * A room created with `private: true` (lifecycle/matchmaking.ts forwards it only for
 * `joinOrCreate` + `private`) also counts against `limit.maxPrivate` and is made private before it
 * is first listed: no listing shows it and `joinOrCreate` never matches it; `joinById` (its code)
 * does. It closes like any room once empty.
 */
export function limitedGameRoom(limit: RoomLimit, seatReservationSeconds = 5): typeof GameRoom {
  return class LimitedGameRoom extends GameRoom {
    private counted = false;
    private countedPrivate = false;

    override onCreate(options: GameRoomOptions): void {
      const hidden = wantsPrivate(options);
      if (limit.count >= limit.max) {
        serverLogger().warn({ maxRooms: limit.max }, 'room refused: room limit reached');
        throw new ServerError(503, `server full: it hosts its limit of ${limit.max} rooms; try again later`);
      }
      if (hidden && limit.privateCount >= limit.maxPrivate) {
        serverLogger().warn({ maxPrivateRooms: limit.maxPrivate }, 'private room refused: limit reached');
        throw new ServerError(
          503,
          limit.maxPrivate === 0
            ? 'private rooms are turned off on this server'
            : `no private room free: this server hosts at most ${limit.maxPrivate}; try again later or quick play`,
        );
      }
      limit.count++;
      this.counted = true;
      if (hidden) {
        limit.privateCount++;
        this.countedPrivate = true;
        this.privateRoom = true;
        // Before the room is first recorded, so it is never listed or matched (no persist yet).
        void this.setPrivate(true);
      }
      // Unused reservations free their seat (and an empty room) quickly.
      this.seatReservationTimeout = seatReservationSeconds;
      super.onCreate(options);
    }

    override onDispose(): void {
      if (this.counted) limit.count--;
      if (this.countedPrivate) limit.privateCount--;
      this.counted = false;
      this.countedPrivate = false;
      super.onDispose();
    }
  };
}
