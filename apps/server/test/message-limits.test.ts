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
  /** A validated message of `type` tagged `tag`; `admit` queues it, `release` the deferred ones. */
  type Tagged = { type: 'view' | 'input'; tag: string | number };
  const view = (tag: string | number): Tagged => ({ type: 'view', tag });

  it('admits within budget, defers the newest over-budget message and releases it once refilled', () => {
    const limits = new ClientLimits<Tagged>();
    const applied: (string | number)[] = [];
    const queue: Tagged[] = [];
    const release = (now: number) => {
      limits.release(now, queue);
      for (const m of queue.splice(0)) applied.push(m.tag);
    };
    const { burst, perSecond } = MESSAGE_BUDGETS.view;
    let fits = 0;
    for (let i = 0; i < 100; i++)
      if (limits.admit(view(i), 0)) {
        fits++;
        applied.push(i);
      }
    expect(fits).toBe(burst);
    expect(applied).toEqual(Array.from({ length: burst }, (_, i) => i));
    release(1);
    expect(applied.length).toBe(burst);
    // One token back after 1/perSecond: the newest message (99), not any older one.
    release(1000 / perSecond + 1);
    expect(applied.at(-1)).toBe(99);
    release(60_000);
    expect(applied.length).toBe(burst + 1);
  });

  it('drops a deferred message when a newer one fits the budget, and on forgetDeferred', () => {
    const limits = new ClientLimits<Tagged>();
    const queue: Tagged[] = [];
    const offer = (tag: string, now: number) => {
      const fits = limits.admit(view(tag), now);
      if (fits) queue.push(view(tag));
      return fits;
    };
    for (let i = 0; i < MESSAGE_BUDGETS.view.burst; i++) offer('burst', 0);
    expect(offer('old', 0)).toBe(false);
    expect(offer('new', 1000)).toBe(true);
    limits.release(60_000, queue);
    expect(queue.map((m) => m.tag).filter((a) => a !== 'burst')).toEqual(['new']);
    for (let i = 0; i < 20; i++) offer('late', 60_000);
    limits.forgetDeferred();
    limits.release(120_000, queue);
    expect(queue.filter((m) => m.tag === 'late').length).toBe(MESSAGE_BUDGETS.view.burst);
  });

  it('keeps budgets per type apart', () => {
    const limits = new ClientLimits<Tagged>();
    for (let i = 0; i < 50; i++) limits.admit(view(i), 0);
    expect(limits.admit({ type: 'input', tag: 0 }, 0)).toBe(true);
  });

  it('lets an eager 240 Hz client steer at the budget rate (simulated 30 s)', () => {
    const limits = new ClientLimits<Tagged>();
    const queue: Tagged[] = [];
    let last = -1;
    let applied = 0;
    const apply = () => {
      for (const m of queue.splice(0)) {
        last = m.tag as number;
        applied++;
      }
    };
    for (let i = 0; i < 240 * 30; i++) {
      const now = (i * 1000) / 240;
      const message: Tagged = { type: 'input', tag: i };
      if (limits.admit(message, now)) queue.push(message);
      limits.release(now + 1, queue);
      apply();
    }
    expect(applied / 30).toBeGreaterThan(MESSAGE_BUDGETS.input.perSecond * 0.95);
    expect(applied / 30).toBeLessThan(MESSAGE_BUDGETS.input.perSecond * 1.05 + 1);
    limits.release(60_000, queue);
    apply();
    expect(last).toBe(240 * 30 - 1);
  });

  it("sets Colyseus' flood cap above an eager 240 Hz client resizing its window", () => {
    expect(MAX_MESSAGES_PER_SECOND).toBeGreaterThan((240 + 400 / 3) * 1.5);
    // …and above a burst of invalid messages, which strikes must end first.
    expect(MAX_MESSAGES_PER_SECOND).toBeGreaterThan(250);
  });
});
