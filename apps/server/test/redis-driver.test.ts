import { RedisDriver } from '@colyseus/redis-driver';
import { Redis } from 'ioredis';
import { describe, expect, it, vi } from 'vitest';
import { recoverListings } from '../src/lifecycle/redis.js';

const listing = { roomId: 'r1', name: 'decla.red', processId: 'p', clients: 0, maxClients: 16 };

/** A driver over a client that never connects; `hgetall` fails once, then answers. */
function driverWithFlakyClient(patch: boolean) {
  const client = new Redis({ lazyConnect: true });
  vi.spyOn(client, 'hgetall')
    .mockRejectedValueOnce(new Error('Connection is closed.'))
    .mockResolvedValue({ r1: JSON.stringify(listing) });
  const driver = new RedisDriver(client);
  return patch ? recoverListings(driver) : driver;
}

describe('RedisDriver listing after an outage', () => {
  it('answers again once Redis does (the stock driver keeps the failed query forever)', async () => {
    const stock = driverWithFlakyClient(false);
    await expect(stock.query({})).rejects.toThrow(/closed/);
    await expect(stock.query({})).rejects.toThrow(/closed/);

    const fixed = driverWithFlakyClient(true);
    await expect(fixed.query({ name: 'decla.red' })).rejects.toThrow(/closed/);
    const rooms = await fixed.query({ name: 'decla.red' });
    expect(rooms.map((room) => room.roomId)).toEqual(['r1']);
    expect((await fixed.query({})).length).toBe(1);
  });
});
