import { describe, expect, it } from 'vitest';
import {
  ClientLimits,
  MAX_MESSAGES_PER_SECOND,
  MESSAGE_BUDGETS,
  STRIKE_LIMIT,
  StrikeMeter,
  TokenBucket,
} from '../src/room/rate-limit.js';

describe('TokenBucket', () => {
  it('allows a burst, then refills at its rate', () => {
    const bucket = new TokenBucket(10, 2, 0);
    expect([bucket.take(0), bucket.take(0), bucket.take(0)]).toEqual([true, true, false]);
    expect(bucket.take(50)).toBe(false);
    expect(bucket.take(100)).toBe(true);
    // Never more than the burst, however long it rested.
    expect([bucket.take(60_000), bucket.take(60_000), bucket.take(60_000)]).toEqual([true, true, false]);
  });
});

describe('StrikeMeter (leaky bucket)', () => {
  it('overflows after capacity strikes in a burst', () => {
    const meter = new StrikeMeter(100, 5);
    const over = Array.from({ length: 101 }, () => meter.add(0));
    expect(over.indexOf(true)).toBe(100);
  });

  it('forgets strikes at its decay rate, so a slow trickle never overflows', () => {
    const meter = new StrikeMeter(100, 5);
    for (let i = 0; i < 50; i++) meter.add(0);
    expect(meter.current(0)).toBe(50);
    expect(meter.current(4000)).toBeCloseTo(30);
    expect(meter.current(20_000)).toBe(0);
    // 4 bad messages a second for an hour (simulated): under the 5/s decay, never dropped.
    const slow = new StrikeMeter(100, 5);
    let dropped = false;
    for (let t = 0; t < 3_600_000; t += 250) dropped ||= slow.add(t);
    expect(dropped).toBe(false);
    expect(slow.current(3_600_000)).toBeLessThan(2);
  });

  it('drops 250 invalid messages in one second after about capacity of them', () => {
    const meter = new StrikeMeter(STRIKE_LIMIT.capacity, STRIKE_LIMIT.decayPerSecond);
    let droppedAt = -1;
    for (let i = 0; i < 250 && droppedAt < 0; i++) if (meter.add(i * 4)) droppedAt = i + 1;
    expect(droppedAt).toBeGreaterThan(STRIKE_LIMIT.capacity);
    expect(droppedAt).toBeLessThan(STRIKE_LIMIT.capacity + 5);
  });
});

describe('ClientLimits', () => {
  it('applies within budget, defers the newest over-budget message and applies it once refilled', () => {
    const limits = new ClientLimits();
    const applied: number[] = [];
    const { burst, perSecond } = MESSAGE_BUDGETS.view;
    let fits = 0;
    for (let i = 0; i < 100; i++) if (limits.offer('view', 0, () => applied.push(i))) fits++;
    expect(fits).toBe(burst);
    expect(applied).toEqual(Array.from({ length: burst }, (_, i) => i));
    limits.flush(1);
    expect(applied.length).toBe(burst);
    // One token back after 1/perSecond: the newest message (99), not any older one.
    limits.flush(1000 / perSecond + 1);
    expect(applied.at(-1)).toBe(99);
    limits.flush(60_000);
    expect(applied.length).toBe(burst + 1);
  });

  it('drops a deferred message when a newer one fits the budget, and on forgetDeferred', () => {
    const limits = new ClientLimits();
    const applied: string[] = [];
    for (let i = 0; i < MESSAGE_BUDGETS.view.burst; i++) limits.offer('view', 0, () => applied.push('burst'));
    expect(limits.offer('view', 0, () => applied.push('old'))).toBe(false);
    expect(limits.offer('view', 1000, () => applied.push('new'))).toBe(true);
    limits.flush(60_000);
    expect(applied.filter((a) => a !== 'burst')).toEqual(['new']);
    for (let i = 0; i < 20; i++) limits.offer('view', 60_000, () => applied.push('late'));
    limits.forgetDeferred();
    limits.flush(120_000);
    expect(applied.filter((a) => a === 'late').length).toBe(MESSAGE_BUDGETS.view.burst);
  });

  it('keeps budgets per type apart', () => {
    const limits = new ClientLimits();
    for (let i = 0; i < 50; i++) limits.offer('view', 0, () => undefined);
    expect(limits.offer('input', 0, () => undefined)).toBe(true);
  });

  it('lets an eager 240 Hz client steer at the budget rate (simulated 30 s)', () => {
    const limits = new ClientLimits();
    let last = -1;
    let applied = 0;
    for (let i = 0; i < 240 * 30; i++) {
      const now = (i * 1000) / 240;
      limits.offer('input', now, () => {
        last = i;
        applied++;
      });
      limits.flush(now + 1);
    }
    expect(applied / 30).toBeGreaterThan(MESSAGE_BUDGETS.input.perSecond * 0.95);
    expect(applied / 30).toBeLessThan(MESSAGE_BUDGETS.input.perSecond * 1.05 + 1);
    limits.flush(60_000);
    expect(last).toBe(240 * 30 - 1);
  });

  it("sets Colyseus' flood cap above an eager 240 Hz client resizing its window", () => {
    expect(MAX_MESSAGES_PER_SECOND).toBeGreaterThan((240 + 400 / 3) * 1.5);
    // …and above a burst of invalid messages, which strikes must end first.
    expect(MAX_MESSAGES_PER_SECOND).toBeGreaterThan(250);
  });
});
