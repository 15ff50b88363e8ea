import { matchMaker, type Room } from '@colyseus/core';
import { asError, type Logger } from './logger.js';

/** The rooms this process hosts, as Colyseus' matchmaker created them. */
export class LocalRooms {
  readonly rooms = new Set<Room>();

  /** Follows the rooms of one registered handler (`server.define(...)`'s return value). */
  track(handler: { on(event: 'create' | 'dispose', listener: (room: Room) => void): unknown }): void {
    handler.on('create', (room) => this.rooms.add(room));
    handler.on('dispose', (room) => this.rooms.delete(room));
  }

  /**
   * Writes this process's listings back to the matchmaker's store after Redis returned: a Redis
   * restarted without persistence has forgotten every room and process, and even one that kept its
   * data missed the changes made during the outage (player counts, metadata, rooms closed since).
   */
  async reRegister(logger: Logger, driver: typeof matchMaker.driver = matchMaker.driver): Promise<boolean> {
    try {
      const mine = await matchMaker.query({ processId: matchMaker.processId });
      const live = new Set([...this.rooms].map((room) => room.roomId));
      for (const stale of mine) if (!live.has(stale.roomId)) await driver.remove(stale.roomId);
      for (const room of this.rooms) {
        // The listing object is the room's own, kept current while Redis was away.
        const listing = (room as unknown as { _listing: Parameters<typeof matchMaker.driver.persist>[0] })
          ._listing;
        if (listing.roomId) await driver.persist(listing, true);
      }
      await matchMaker.stats.persist(true);
      logger.info({ rooms: this.rooms.size }, 'rooms re-registered with Redis');
      return true;
    } catch (error) {
      logger.warn({ err: asError(error) }, 're-registering rooms with Redis failed');
      return false;
    }
  }
}
