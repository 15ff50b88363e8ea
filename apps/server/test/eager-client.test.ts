import { clampViewArea } from '@decla-red/game-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { MAX_MESSAGES_PER_SECOND, STRIKE_LIMIT } from '../src/room/rate-limit.js';
import {
  counted,
  createGameRoom,
  input,
  type Joined,
  join,
  leaveCode,
  sessionOf,
  startTestGame,
  type TestGame,
  until,
} from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame({ botCount: 0 });
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

const DURATION_MS = 30_000;

/**
 * Sends `count(elapsed)` messages so far, like a client sending on every display frame: polled every
 * 2 ms; after a stall of more than 250 ms it skips frames instead of bursting (as a display drops
 * frames), so a loaded test machine cannot make it flood.
 */
function pace(rate: number, send: (i: number) => void): { stop: () => number } {
  const start = performance.now();
  let sent = 0;
  const timer = setInterval(() => {
    const due = Math.floor(((performance.now() - start) * rate) / 1000);
    let frame = Math.max(sent, due - Math.ceil(rate / 4));
    while (frame < due) send(frame++);
    sent = frame;
  }, 2);
  return {
    stop: () => {
      clearInterval(timer);
      return sent;
    },
  };
}

/** Input on every frame at `hz`, aim sweeping like a mouse; returns how many were sent. */
function eagerInput(joined: Joined, hz: number) {
  let count = 0;
  const pacer = pace(hz, (i) => {
    joined.client.send('input', input(i, i / 50, Math.sin(i / 100), i % 60 < 10));
    count++;
  });
  return {
    stop: () => {
      pacer.stop();
      return count;
    },
  };
}

/** A window-edge drag: `total` view messages at `total / ms`, every one a new size. */
async function resizeDrag(joined: Joined, total: number, ms: number): Promise<number> {
  let sent = 0;
  const pacer = pace((total * 1000) / ms, () => {
    if (sent >= total) return;
    joined.client.send('view', { width: 1200 + sent * 7, height: 900 + (sent % 50) * 3 });
    sent++;
  });
  await until(() => sent >= total, ms * 3, 'resize drag');
  pacer.stop();
  return sent;
}

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, Math.max(0, ms)));

/** Until `performance.now()` reaches `at` (timers may fire a fraction of a millisecond early). */
async function sleepUntil(at: number): Promise<void> {
  while (performance.now() < at) await sleep(at - performance.now() + 1);
}

describe('an eager honest client', () => {
  it(
    'sending valid input at 144 and 240 Hz plus 400 views in 3 s stays connected for 30 s and keeps its character',
    async () => {
      const room = await createGameRoom();
      const slow = await join(t, room, { playerName: '144 Hz' });
      const fast = await join(t, room, { playerName: '240 Hz' });
      let left = 0;
      slow.client.onLeave(() => left++);
      fast.client.onLeave(() => left++);
      const invalidBefore = await counted((m) => m.rejectedMessages);
      const throttledBefore = await counted((m) => m.throttledMessages);
      const started = performance.now();
      const a = eagerInput(slow, 144);
      const b = eagerInput(fast, 240);
      // A drag on each at different moments (2–5 s, 8–11 s), and the fast one again at the end.
      await sleep(2000);
      const dragged = [await resizeDrag(slow, 400, 3000)];
      await sleepUntil(started + 8000);
      dragged.push(await resizeDrag(fast, 400, 3000));
      await sleepUntil(started + DURATION_MS - 3200);
      dragged.push(await resizeDrag(fast, 400, 3000));
      await sleepUntil(started + DURATION_MS);
      const sent = [a.stop(), b.stop()] as const;
      const seconds = (performance.now() - started) / 1000;
      console.log(
        `eager clients: ${seconds.toFixed(1)} s, inputs ${sent[0]} (${(sent[0] / seconds).toFixed(0)}/s) and ` +
          `${sent[1]} (${(sent[1] / seconds).toFixed(0)}/s), views ${dragged.join('+')}, ` +
          `throttled ${(await counted((m) => m.throttledMessages)) - throttledBefore}`,
      );
      // The test really sent about what it claims (a loaded machine drops some frames).
      expect(seconds).toBeGreaterThanOrEqual(DURATION_MS / 1000);
      expect(sent[0] / seconds).toBeGreaterThan(144 * 0.8);
      expect(sent[1] / seconds).toBeGreaterThan(240 * 0.8);
      expect(dragged).toEqual([400, 400, 400]);

      // Still connected (a flood cap below the honest rate fails here).
      expect(left).toBe(0);
      expect(slow.client.connection.isOpen && fast.client.connection.isOpen).toBe(true);
      // The newest input and view win, after the budgets refill.
      slow.client.send('input', input(1e6, Math.PI / 2, -1, false));
      fast.client.send('view', { width: 100_000, height: 1 });
      await until(() => room.sim.byId.get(slow.client.sessionId)?.moveX === -1, 2000, 'last input applied');
      const bounded = clampViewArea({ x: 0, y: 0, width: 100_000, height: 1 });
      await until(
        () => sessionOf(room, fast.client.sessionId).interest.width === bounded.width,
        2000,
        'last view',
      );

      for (const joined of [slow, fast]) {
        const id = joined.client.sessionId;
        expect(joined.client.connection.isOpen).toBe(true);
        expect(room.state.players.get(id)?.connected).toBe(true);
        expect(room.sim.byId.get(id)).toBeDefined();
        expect(joined.rejected).toEqual([]);
        expect(sessionOf(room, id).limits.strikes.current(Date.now())).toBe(0);
      }
      expect(left).toBe(0);
      expect(await counted((m) => m.rejectedMessages)).toBe(invalidBefore);
      // Over-budget valid messages were dropped silently, and counted.
      expect(
        (await counted((m) => m.throttledMessages, { type: 'input' })) - throttledBefore,
      ).toBeGreaterThan(1000);
      expect(await counted((m) => m.throttledMessages, { type: 'view' })).toBeGreaterThan(1000);
    },
    DURATION_MS + 15_000,
  );

  it('does not save a client sending 250 invalid inputs in 1 s: 4002 after about 100 strikes', async () => {
    const room = await createGameRoom();
    const good = await join(t, room, { playerName: 'good' });
    const bad = await join(t, room, { playerName: 'bad' });
    const closed = leaveCode(bad);
    const invalidBefore = await counted((m) => m.rejectedMessages, { reason: 'invalid' });
    const kickedBefore = await counted((m) => m.kickedClients, { reason: 'strikes' });
    let sent = 0;
    const pacer = pace(250, (i) => {
      if (i >= 250 || !bad.client.connection.isOpen) return;
      bad.client.send('input', { ...input(i), moveX: Number.NaN });
      sent++;
    });
    const code = await closed;
    pacer.stop();
    const strikes = (await counted((m) => m.rejectedMessages, { reason: 'invalid' })) - invalidBefore;
    expect(code).toBe(4002);
    // Closed by the strikes (a little over capacity: some decayed while it sent), not by the
    // flood cap, which 250 a second are far below.
    expect(strikes).toBeGreaterThan(STRIKE_LIMIT.capacity);
    expect(strikes).toBeLessThanOrEqual(STRIKE_LIMIT.capacity + STRIKE_LIMIT.decayPerSecond + 1);
    expect(sent).toBeLessThan(MAX_MESSAGES_PER_SECOND);
    expect((await counted((m) => m.kickedClients, { reason: 'strikes' })) - kickedBefore).toBe(1);
    await until(() => !room.state.players.has(bad.client.sessionId), 3000, 'no seat kept for the attacker');
    expect(good.client.connection.isOpen).toBe(true);
  });
});
