import { clampViewArea, FAIR_VIEW_AREA, FAIR_VIEW_MAX_ASPECT } from '@decla-red/game-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { MAX_MESSAGES_PER_SECOND, MESSAGE_BUDGETS, STRIKE_LIMIT } from '../src/room/rate-limit.js';
import { randomValue, rng } from './fuzz.js';
import {
  counted,
  createGameRoom,
  emptySpot,
  input,
  join,
  leaveCode,
  place,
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

describe('bad input', () => {
  it('closes a client sending random payloads (4002 after ~100 strikes) while serving another', async () => {
    const room = await createGameRoom();
    const good = await join(t, room, { playerName: 'good' });
    const bad = await join(t, room, { playerName: 'bad' });
    const closed = leaveCode(bad);
    const invalidBefore = await counted((m) => m.rejectedMessages, { reason: 'invalid' });
    const kickedBefore = await counted((m) => m.kickedClients, { reason: 'strikes' });
    const next = rng(1234);
    const types = ['input', 'view', 'clientStats', 'nonsense', 'welcome', '', 'x'.repeat(100)];
    let patches = 0;
    good.client.onStateChange(() => patches++);
    let sent = 0;
    for (let i = 0; i < 600 && bad.client.connection.isOpen; i++) {
      const type = types[Math.floor(next() * types.length)] ?? 'input';
      try {
        bad.client.send(type, randomValue(next));
        sent++;
      } catch {
        // The SDK may refuse to encode some values; that is the client's problem.
      }
      if (i % 50 === 0) await new Promise((resolve) => setTimeout(resolve, 5));
    }
    expect(await closed).toBe(4002);
    // Every random payload is invalid: the strikes overflowed a little past capacity (a few decayed
    // while it sent), long before the flood cap.
    const strikes = (await counted((m) => m.rejectedMessages, { reason: 'invalid' })) - invalidBefore;
    expect(strikes).toBeGreaterThan(STRIKE_LIMIT.capacity);
    expect(strikes).toBeLessThanOrEqual(STRIKE_LIMIT.capacity + STRIKE_LIMIT.decayPerSecond + 1);
    expect(sent).toBeGreaterThanOrEqual(strikes);
    expect((await counted((m) => m.kickedClients, { reason: 'strikes' })) - kickedBefore).toBe(1);
    await until(() => !room.state.players.has(bad.client.sessionId), 3000, 'attacker removed');

    // The other client still plays: its input moves its character and patches keep coming.
    const before = patches;
    const spot = emptySpot(room.sim);
    place(room.sim, good.client.sessionId, spot.x, spot.y);
    good.client.send('input', { seq: 2, moveX: 1, moveY: 0, aimX: 1, aimY: 0, shoot: false });
    await until(
      () => (room.sim.character(good.client.sessionId)?.x ?? spot.x) > spot.x + 50,
      3000,
      'movement',
    );
    await until(() => patches > before + 5, 3000, 'patches for the good client');
    expect(good.client.connection.isOpen).toBe(true);
    expect(room.state.players.get(good.client.sessionId)?.connected).toBe(true);
  });

  it('closes a client on its first undecodable frame (Colyseus, 4002, no strike), and survives noise', async () => {
    const room = await createGameRoom();
    const good = await join(t, room, { playerName: 'good' });
    const broken = await join(t, room, { playerName: 'broken' });
    const noisy = await join(t, room, { playerName: 'noisy' });
    const brokenClosed = leaveCode(broken);
    const noisyClosed = leaveCode(noisy);
    const invalidBefore = await counted((m) => m.rejectedMessages);
    const kickedBefore = await counted((m) => m.kickedClients);
    // ROOM_DATA (13), type "input" as a fixstr, then a payload cut short (str8 without its length).
    broken.client.connection.send(new Uint8Array([13, 0xa5, ...new TextEncoder().encode('input'), 0xd9]));
    expect(await brokenClosed).toBe(4002);
    // Random frames of every protocol code: the room lives, and the one that carries LEAVE_ROOM (12)
    // in its code bits ends the connection as a consented leave (4000), seeded so it replays.
    const next = rng(99);
    const frames = Array.from({ length: 40 }, () => new Uint8Array(32).map(() => Math.floor(next() * 256)));
    expect(frames.findIndex((f) => ((f[0] ?? 0) & 31) === 12)).toBeGreaterThanOrEqual(0);
    for (const frame of frames) if (noisy.client.connection.isOpen) noisy.client.connection.send(frame);
    expect(await noisyClosed).toBe(4000);
    expect(await counted((m) => m.kickedClients)).toBe(kickedBefore);
    expect(await counted((m) => m.rejectedMessages)).toBe(invalidBefore);
    let patches = 0;
    good.client.onStateChange(() => patches++);
    await until(() => patches > 3, 3000, 'patches for the good client');
    expect(good.client.connection.isOpen).toBe(true);
  });

  it('drops invalid messages with a reason and keeps the last valid input', async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'a' });
    a.client.send('input', { seq: 1, moveX: 0.5, moveY: 0, aimX: 0, aimY: 1, shoot: false });
    a.client.send('input', { seq: 2, moveX: Number.NaN, moveY: 0, aimX: 0, aimY: 1, shoot: true });
    await until(() => a.rejected.length > 0, 2000, 'rejection notice');
    expect(a.rejected[0]).toEqual({ type: 'input', reason: 'moveX must be a finite number' });
    // The valid frame is queued, drained by the next tick into the character's input queue and
    // applied at the next input step, which on a slow machine can come after the rejection notice.
    const ch = room.sim.byId.get(a.client.sessionId);
    await until(() => ch?.moveX === 0.5, 2000, 'valid input applied');
    const tick = room.sim.tick;
    await until(() => room.sim.tick > tick + 20, 2000, 'more steps');
    expect(ch?.moveX).toBe(0.5);
    expect(ch?.shoot).toBe(false);
  });

  it('throttles a burst of valid views silently and applies the newest once the budget refills', async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'resizer' });
    const throttledBefore = await counted((m) => m.throttledMessages, { type: 'view' });
    for (let i = 0; i < 100; i++) a.client.send('view', { width: 1000 + i, height: 1000 });
    const last = clampViewArea({ x: 0, y: 0, width: 1099, height: 1000 });
    const session = sessionOf(room, a.client.sessionId);
    await until(() => session.interest.width === last.width, 3000, 'newest view applied');
    expect(session.interest.height).toBe(last.height);
    const throttled = (await counted((m) => m.throttledMessages, { type: 'view' })) - throttledBefore;
    expect(throttled).toBeGreaterThanOrEqual(100 - MESSAGE_BUDGETS.view.burst - 1);
    expect(a.rejected).toEqual([]);
    expect(session.limits.strikes.current(Date.now())).toBe(0);
    expect(a.client.connection.isOpen).toBe(true);
  });
});

describe('hard limits', () => {
  it("Colyseus' flood cap, not strikes, closes a flood of valid input; a burst under the cap is kept", async () => {
    const room = await createGameRoom();
    const good = await join(t, room, { playerName: 'steady' });
    const eager = await join(t, room, { playerName: 'eager' });
    const flooder = await join(t, room, { playerName: 'flooder' });
    const flooderLeft = leaveCode(flooder);
    let eagerLeft = false;
    eager.client.onLeave(() => {
      eagerLeft = true;
    });
    const strikesBefore = await counted((m) => m.rejectedMessages);
    const kickedBefore = await counted((m) => m.kickedClients);
    // Under the cap in one burst: throttled, never closed.
    const under = MAX_MESSAGES_PER_SECOND - 100;
    for (let i = 0; i < under; i++) eager.client.send('input', input(i, i / 10));
    // Over it: every message valid, so no strike can be what closes it.
    for (let i = 0; i < MAX_MESSAGES_PER_SECOND + 400; i++) flooder.client.send('input', input(i, i / 10));
    expect(await flooderLeft).toBe(4002);
    await new Promise((resolve) => setTimeout(resolve, 500));
    expect(eagerLeft).toBe(false);
    expect(eager.client.connection.isOpen).toBe(true);
    expect(await counted((m) => m.rejectedMessages)).toBe(strikesBefore);
    expect(await counted((m) => m.kickedClients)).toBe(kickedBefore);
    expect(sessionOf(room, eager.client.sessionId).limits.strikes.current(Date.now())).toBe(0);
    // The flooder (4002) gets no reconnection window.
    await until(() => !room.state.players.has(flooder.client.sessionId), 3000, 'flooder removed');
    let patches = 0;
    good.client.onStateChange(() => patches++);
    await until(() => patches > 3, 3000, 'patches after the flooder left');
    expect(good.client.connection.isOpen).toBe(true);
  });

  it('closes the socket of an oversized frame and keeps its seat for the reconnection window', async () => {
    const room = await createGameRoom();
    const giant = await join(t, room, { playerName: 'giant' });
    const giantLeft = leaveCode(giant);
    // Over the transport's 4 KB inbound limit.
    giant.client.send('view', { width: 1000, height: 1000, padding: 'x'.repeat(8000) });
    // ws closes it as a protocol error (1009 on the server side; the SDK sees an abnormal close).
    expect(await giantLeft).toBeGreaterThanOrEqual(1000);
    await until(() => room.state.players.get(giant.client.sessionId)?.connected === false, 3000, 'seat held');
  });
});

describe('interest management', () => {
  it('sends only nearby entities, and a bigger requested view does not see further', async () => {
    const room = await createGameRoom();
    // No patch (and so no welcome) until the view below has been applied.
    await until(() => room.patchRate !== null, 1000, 'patch timer started');
    const patchRate = room.patchRate;
    room.patchRate = null;
    const a = await join(t, room, { playerName: 'watcher' });
    a.client.send('view', { width: 100_000, height: 20_000 });
    const asked = clampViewArea({ x: 0, y: 0, width: 100_000, height: 20_000 });
    await until(
      () => sessionOf(room, a.client.sessionId).interest.width === asked.width,
      2000,
      'view applied',
    );
    room.patchRate = patchRate;
    // The welcome reports the view the server honours for that request: the fair area, aspect ≤ 3.
    const welcome = await a.welcome;
    expect(welcome.viewWidth).toBeCloseTo(asked.width, 6);
    expect(welcome.viewHeight).toBeCloseTo(asked.height, 6);
    expect(welcome.viewWidth * welcome.viewHeight).toBeCloseTo(FAIR_VIEW_AREA, 0);
    expect(welcome.viewWidth / welcome.viewHeight).toBeCloseTo(FAIR_VIEW_MAX_ASPECT, 6);
    const b = await join(t, room, { playerName: 'far' });
    const spot = emptySpot(room.sim, 2500);
    place(room.sim, a.client.sessionId, spot.x, spot.y);
    place(room.sim, b.client.sessionId, spot.x + 4000, spot.y);
    const farId = b.client.sessionId;
    await until(() => a.client.state.characters.get(farId) === undefined, 2000, 'far character dropped');
    expect(a.client.state.planets.size).toBeLessThan(room.state.planets.size);
    // Directions still point at it: +x is 0 degrees.
    await until(() => (a.directions.at(-1)?.enemies ?? []).includes(0), 2000, 'direction arrow');
    for (const view of [
      { width: 100_000, height: 100_000 },
      { width: 100_000, height: 1 },
      { width: 9000, height: 3000 },
    ]) {
      a.client.send('view', view);
      await new Promise((resolve) => setTimeout(resolve, 200));
      expect(a.client.state.characters.get(farId)).toBeUndefined();
    }
    // Coming closer brings it into view.
    place(room.sim, b.client.sessionId, spot.x + 1000, spot.y);
    await until(() => a.client.state.characters.get(farId) !== undefined, 2000, 'near character shown');
  });
});
