import { afterEach, describe, expect, it } from 'vitest';
import { AddressBudget, type AddressLimits } from '../src/limits/address-budget.js';

const limits: AddressLimits = {
  maxSeats: 3,
  matchmakeRate: 2,
  matchmakeBurst: 4,
  maxPrivateRooms: 1,
  maxStreams: 2,
  reservationSeconds: 60,
};
let budget: AddressBudget | undefined;
afterEach(() => budget?.close());

describe('address budget', () => {
  it('refills its token bucket at the rate and says when to retry', () => {
    let now = 0;
    budget = new AddressBudget({ ...limits, maxSeats: 100 }, () => now);
    for (let i = 0; i < 4; i++) {
      const done = budget.beginMatchmake('a');
      expect(typeof done).toBe('function');
      if (typeof done === 'function') done();
    }
    const refused = budget.beginMatchmake('a');
    expect(refused).toMatchObject({ reason: 'rate', retryAfterSeconds: 1 });
    // Another address has its own bucket.
    expect(typeof budget.beginMatchmake('b')).toBe('function');
    now += 500; // one token back at 2/s
    expect(typeof budget.beginMatchmake('a')).toBe('function');
    expect(budget.beginMatchmake('a')).toMatchObject({ reason: 'rate' });
  });

  it('counts reservations, calls in flight and sockets against one cap; a reservation becomes its socket', () => {
    budget = new AddressBudget({ ...limits, matchmakeBurst: 100 });
    const first = budget.beginMatchmake('a');
    const second = budget.beginMatchmake('a');
    if (typeof first !== 'function' || typeof second !== 'function') throw new Error('refused');
    first('s1');
    expect(budget.seats('a')).toBe(2); // one reserved, one in flight
    second('s2');
    const close = budget.openSocket('a', 's1');
    expect(close).not.toBeNull();
    expect([budget.sockets('a'), budget.reservations('a'), budget.seats('a')]).toEqual([1, 1, 2]);
    expect(typeof budget.beginMatchmake('a')).toBe('function'); // third seat, in flight
    expect(budget.beginMatchmake('a')).toMatchObject({ reason: 'seats' });
    expect(budget.openSocket('a', null)).toBeNull();
    close?.();
    expect(budget.sockets('a')).toBe(0);
  });

  it('lets reservations lapse', async () => {
    budget = new AddressBudget({ ...limits, reservationSeconds: 0.05 });
    const done = budget.beginMatchmake('a');
    if (typeof done === 'function') done('s1');
    expect(budget.reservations('a')).toBe(1);
    await new Promise((resolve) => setTimeout(resolve, 100));
    expect(budget.seats('a')).toBe(0);
  });

  it('shares private rooms and streams per address', () => {
    budget = new AddressBudget(limits);
    const alive = new Set(['r1']);
    expect(budget.mayOpenPrivate('a', (id) => alive.has(id))).toBeNull();
    budget.openedPrivate('a', 'r1');
    expect(budget.mayOpenPrivate('a', (id) => alive.has(id))).toMatchObject({ reason: 'private-rooms' });
    expect(budget.mayOpenPrivate('b', (id) => alive.has(id))).toBeNull();
    alive.delete('r1'); // disposed rooms stop counting
    expect(budget.mayOpenPrivate('a', (id) => alive.has(id))).toBeNull();
    const streams = [budget.openStream('a'), budget.openStream('a'), budget.openStream('a')];
    expect(streams.map((s) => s !== null)).toEqual([true, true, false]);
    streams[0]?.();
    expect(budget.openStream('a')).not.toBeNull();
  });
});
