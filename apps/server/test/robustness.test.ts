import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { createGameRoom, emptySpot, join, place, startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame({ botCount: 0 });
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

/** Deterministic pseudo-random generator (mulberry32) so a failure can be replayed. */
function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let x = Math.imul(a ^ (a >>> 15), 1 | a);
    x = (x + Math.imul(x ^ (x >>> 7), 61 | x)) ^ x;
    return ((x ^ (x >>> 14)) >>> 0) / 4294967296;
  };
}

function randomValue(next: () => number, depth = 0): unknown {
  const pick = Math.floor(next() * 10);
  switch (pick) {
    case 0:
      return next() * 2e9 - 1e9;
    case 1:
      return [Number.NaN, Number.POSITIVE_INFINITY, Number.NEGATIVE_INFINITY, -0][Math.floor(next() * 4)];
    case 2:
      return 'x'.repeat(Math.floor(next() * 300));
    case 3:
      return next() < 0.5;
    case 4:
      return null;
    case 5:
      return depth > 2
        ? 1
        : Array.from({ length: Math.floor(next() * 5) }, () => randomValue(next, depth + 1));
    case 6:
      return depth > 2
        ? {}
        : Object.fromEntries(
            ['seq', 'moveX', 'aimY', 'shoot', 'width', 'fps', '__proto__', 'constructor'].map((k) => [
              k,
              randomValue(next, depth + 1),
            ]),
          );
    case 7:
      return { seq: 1, moveX: next() * 4 - 2, moveY: 0, aimX: 1, aimY: 0, shoot: 'yes' };
    case 8:
      return new Uint8Array(Math.floor(next() * 64)).map(() => Math.floor(next() * 256));
    default:
      return undefined;
  }
}

describe('bad input', () => {
  it('survives malformed, random and flooding payloads from one client while serving another', async () => {
    const room = await createGameRoom();
    const good = await join(t, room, { playerName: 'good' });
    const bad = await join(t, room, { playerName: 'bad' });
    const next = rng(1234);
    const types = ['input', 'view', 'clientStats', 'nonsense', 'welcome', '', 'x'.repeat(100)];
    let patches = 0;
    good.client.onStateChange(() => patches++);
    for (let i = 0; i < 600; i++) {
      const type = types[Math.floor(next() * types.length)] ?? 'input';
      try {
        bad.client.send(type, randomValue(next));
      } catch {
        // The SDK may refuse to encode some values; that is the client's problem.
      }
      if (i % 50 === 0) await new Promise((resolve) => setTimeout(resolve, 5));
    }
    // Raw garbage frames straight onto the socket.
    for (let i = 0; i < 20; i++) {
      try {
        bad.client.connection.send(new Uint8Array(32).map(() => Math.floor(next() * 256)));
      } catch {
        break;
      }
    }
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
    expect(room.sim.tick).toBeGreaterThan(0);
    expect(room.state.players.get(good.client.sessionId)?.connected).toBe(true);
  });

  it('drops invalid messages with a reason and keeps the last valid input', async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'a' });
    a.client.send('input', { seq: 1, moveX: 0.5, moveY: 0, aimX: 0, aimY: 1, shoot: false });
    a.client.send('input', { seq: 2, moveX: Number.NaN, moveY: 0, aimX: 0, aimY: 1, shoot: true });
    await until(() => a.rejected.length > 0, 2000, 'rejection notice');
    expect(a.rejected[0]).toEqual({ type: 'input', reason: 'moveX must be a finite number' });
    const ch = room.sim.byId.get(a.client.sessionId);
    expect(ch?.moveX).toBe(0.5);
    expect(ch?.shoot).toBe(false);
  });

  it('rate-limits a flood without disconnecting at once', async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'flood' });
    for (let i = 0; i < 100; i++) a.client.send('view', { width: 1000 + i, height: 1000 });
    await until(() => a.rejected.some((r) => r.reason === 'rate limit'), 2000, 'rate limit notice');
    expect(a.client.connection.isOpen).toBe(true);
  });
});

describe('hard limits', () => {
  it('disconnects a client that floods or sends oversized frames, and keeps serving the others', async () => {
    const room = await createGameRoom();
    const good = await join(t, room, { playerName: 'steady' });
    const flooder = await join(t, room, { playerName: 'flooder' });
    const giant = await join(t, room, { playerName: 'giant' });
    const flooderLeft = new Promise<number>((resolve) => flooder.client.onLeave(resolve));
    const giantLeft = new Promise<number>((resolve) => giant.client.onLeave(resolve));
    flooder.client.reconnection.enabled = false;
    giant.client.reconnection.enabled = false;
    for (let i = 0; i < 1000; i++)
      flooder.client.send('input', { seq: i, moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: false });
    // Over the transport's 4 KB inbound limit.
    giant.client.send('view', { width: 1000, height: 1000, padding: 'x'.repeat(8000) });
    expect(await flooderLeft).toBe(4002);
    expect(await giantLeft).toBeGreaterThanOrEqual(1000);
    let patches = 0;
    good.client.onStateChange(() => patches++);
    await until(() => patches > 3, 3000, 'patches after the abusers left');
    // The flooder (4002) gets no reconnection window; the oversized frame looks like a network
    // loss (1006) and waits out its window, disconnected.
    await until(() => !room.state.players.has(flooder.client.sessionId), 3000, 'flooder removed');
    expect(room.state.players.get(giant.client.sessionId)?.connected).toBe(false);
    expect(good.client.connection.isOpen).toBe(true);
  });
});

describe('interest management', () => {
  it('sends only nearby entities, and a bigger requested view does not see further', async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'watcher' });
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
    const welcome = await a.welcome;
    expect(welcome.viewWidth * welcome.viewHeight).toBeLessThanOrEqual(1920 * 1080 * 4 + 1);
  });
});
