import { describe, expect, it } from 'vitest';
import { OutageWrites } from '../src/lifecycle/redis-writes.js';
import { captureLogs } from './log-capture.js';

describe('Redis writes during an outage', () => {
  it('resolve at once while down (logged once per kind), and resolve, logged, when a write fails', async () => {
    let down = false;
    const { logger, lines } = captureLogs();
    const writes = new OutageWrites(() => down, logger);
    const listing = { clients: 2 };
    const target = {
      async update(room: { clients: number }, inc: number) {
        room.clients += inc; // applied before the write, like RedisDriver.update
        await new Promise((resolve) => setTimeout(resolve, 50));
        throw new Error(down ? 'Reached the max retries per request limit' : 'WRONGTYPE');
      },
      async remove() {
        throw new Error('Connection is closed.');
      },
    };
    writes.wrap(target, 'driver', ['update', 'remove']);
    await expect(target.update(listing, -1)).resolves.toBeUndefined();
    await expect(target.remove()).resolves.toBeUndefined();
    down = true;
    const started = Date.now();
    await expect(target.update(listing, -1)).resolves.toBeUndefined();
    await target.update(listing, -1);
    expect(Date.now() - started).toBeLessThan(40);
    expect(listing.clients).toBe(-1);
    const kinds = () => lines.filter((l) => l['kind'] !== undefined).map((l) => `${l['kind']}: ${l['msg']}`);
    const failed = 'matchmaking store write failed; the room goes on';
    const away = 'Redis away: write skipped, re-registration repairs it on recovery';
    expect(kinds()).toEqual([`driver.update: ${failed}`, `driver.remove: ${failed}`]);
    writes.recovered();
    await target.update(listing, 1);
    expect(kinds()).toEqual([
      `driver.update: ${failed}`,
      `driver.remove: ${failed}`,
      `driver.update: ${away}`,
    ]);
    expect(writes.skipped.get('driver.update')).toBe(4);
  });
});
