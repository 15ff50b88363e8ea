import { ServerError } from '@colyseus/core';
import type { GameRoomOptions } from '../config/room-options.js';
import { serverLogger } from '../lifecycle/logger.js';
import { GameRoom } from './GameRoom.js';

/** How many game rooms this process hosts, against its limit. */
export class RoomLimit {
  count = 0;
  constructor(public max: number) {}
}

/**
 * GameRoom counted against `limit`: creating one more than `limit.max` in this process fails
 * with a 503 "server full" (so `joinOrCreate` answers that when every room is full), whoever
 * asked for it. The count is taken synchronously in `onCreate`, so concurrent requests cannot
 * overshoot it. Seats reserved and never used expire after `seatReservationSeconds`.
 */
export function limitedGameRoom(limit: RoomLimit, seatReservationSeconds = 5): typeof GameRoom {
  return class LimitedGameRoom extends GameRoom {
    private counted = false;

    override onCreate(options: GameRoomOptions): void {
      if (limit.count >= limit.max) {
        serverLogger().warn({ maxRooms: limit.max }, 'room refused: room limit reached');
        throw new ServerError(503, `server full: it hosts its limit of ${limit.max} rooms; try again later`);
      }
      limit.count++;
      this.counted = true;
      // Unused reservations free their seat (and an empty room) quickly.
      this.seatReservationTimeout = seatReservationSeconds;
      super.onCreate(options);
    }

    override onDispose(): void {
      if (this.counted) limit.count--;
      this.counted = false;
      super.onDispose();
    }
  };
}
