import { ColyseusSDK } from '@colyseus/sdk';
import { afterEach, describe, expect, it } from 'vitest';
import { closeAgents, postFrom } from './from-address.js';
import { startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame | undefined;
afterEach(async () => {
  await t?.game.close();
  t = undefined;
  closeAgents();
});

const FLOODER = '127.0.0.2';

describe('one hostile address', () => {
  it('cannot lock others out: 32 reservation requests in flight for 8 s, honest joins within 2 s', async () => {
    t = await startTestGame(
      { botCount: 0 },
      {},
      { maxRooms: 16, maxSocketsPerIp: 8, matchmakeRate: 2, matchmakeBurst: 10, seatReservationSeconds: 5 },
    );
    const game = t.game;
    const url = t.url;
    const floodEnds = Date.now() + 8000;
    const statuses = new Map<number, number>();
    let mostHeld = 0;
    const watch = setInterval(() => {
      mostHeld = Math.max(mostHeld, game.budget.seats(FLOODER));
    }, 10);
    // Never opens a socket: every 200 is a seat held until it lapses.
    const worker = async () => {
      while (Date.now() < floodEnds) {
        const answer = await postFrom(url, '/matchmake/joinOrCreate/decla.red', { playerName: 'f' }, FLOODER);
        statuses.set(answer.status, (statuses.get(answer.status) ?? 0) + 1);
      }
    };
    const flood = Promise.all(Array.from({ length: 32 }, worker));
    const sdk = new ColyseusSDK(url.replace('http', 'ws'));
    const joinTimes: number[] = [];
    for (const at of [1000, 3500, 6000]) {
      await new Promise((resolve) => setTimeout(resolve, at - (8000 - (floodEnds - Date.now()))));
      const started = performance.now();
      const room = await sdk.joinOrCreate('decla.red', { playerName: 'honest' });
      joinTimes.push(performance.now() - started);
      await room.leave();
    }
    await flood;
    clearInterval(watch);
    const granted = statuses.get(200) ?? 0;
    const total = [...statuses.values()].reduce((a, b) => a + b, 0);
    console.log(
      `flood: ${total} requests (${JSON.stringify(Object.fromEntries(statuses))}), flooder held at most ` +
        `${mostHeld} seats; honest joins took ${joinTimes.map((ms) => ms.toFixed(0)).join(', ')} ms`,
    );
    expect(Math.max(...joinTimes)).toBeLessThan(2000);
    expect(mostHeld).toBeLessThanOrEqual(8);
    expect(granted).toBeGreaterThan(0);
    // Everything else was refused by the budget, not by a full server.
    expect(total - granted).toBe(statuses.get(429) ?? 0);
    // Unused reservations still lapse: the flooder's seats come back.
    await until(() => game.budget.seats(FLOODER) === 0, 8000, 'flooder reservations to lapse');
  }, 30_000);
});
