import { request } from 'node:http';
import { matchMaker } from '@colyseus/core';
import { ColyseusSDK } from '@colyseus/sdk';
import { afterEach, describe, expect, it } from 'vitest';
import { resolveRoomOptions } from '../src/config/room-options.js';
import type { GameRoom } from '../src/room/GameRoom.js';
import { closeAgents, postFrom } from './from-address.js';
import { startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame | undefined;
afterEach(async () => {
  await t?.game.close();
  t = undefined;
  closeAgents();
});

/** The address limits of a real server (startTestGame widens them for multi-client tests). */
const REAL_BUDGETS = { maxSocketsPerIp: 8, matchmakeRate: 2, matchmakeBurst: 10, maxPrivateRoomsPerIp: 2 };

const localGameRooms = async () => (await matchMaker.query({ name: 'decla.red' })).length;

function post(url: string, path: string, body: object) {
  return fetch(`${url}${path}`, {
    method: 'POST',
    headers: { 'content-type': 'application/json' },
    body: JSON.stringify(body),
  });
}

describe('abuse limits', () => {
  it('refuses client-made rooms: 60 POST /matchmake/create leave the room count as it was', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxRooms: 4 });
    await t.game.openRoom();
    const answers = await Promise.all(
      Array.from({ length: 60 }, () => post(t!.url, '/matchmake/create/decla.red', { playerName: 'spam' })),
    );
    const bodies = await Promise.all(answers.map((a) => a.json() as Promise<{ error?: string }>));
    expect(new Set(answers.map((a) => a.status))).toEqual(new Set([520]));
    expect(bodies[0]?.error).toMatch(/use joinOrCreate/);
    expect(await localGameRooms()).toBe(1);
  });

  it('opens rooms only up to the room limit when 60 addresses ask at once; unused seats expire', async () => {
    t = await startTestGame({ botCount: 0, playerLimit: 1 }, {}, { maxRooms: 3, seatReservationSeconds: 1 });
    let most = 0;
    const watch = setInterval(() => {
      most = Math.max(most, matchMaker.stats.local.roomCount);
    }, 2);
    // 60 different clients (127.0.1.1–60): the server really is full, no address over its budget.
    const answers = await Promise.all(
      Array.from({ length: 60 }, (_, i) =>
        postFrom(t!.url, '/matchmake/joinOrCreate/decla.red', { playerName: 'x' }, `127.0.1.${i + 1}`),
      ),
    );
    clearInterval(watch);
    const ok = answers.filter((a) => a.status === 200).length;
    const full = answers.filter((a) => a.status === 503);
    // A lapsed seat (1 s) frees its room for a later request, so a few more than 3 may get one.
    expect(ok).toBeGreaterThanOrEqual(3);
    expect(ok + full.length).toBe(60);
    expect(full.length).toBeGreaterThan(40);
    expect(most).toBeLessThanOrEqual(3);
    const refusal = JSON.parse(full[0]?.body ?? '{}') as { error?: string };
    expect(refusal.error).toMatch(/server full.*3 rooms/);
    // Nobody connected with those seats: they lapse, the empty rooms close, the slots come back.
    await until(() => matchMaker.stats.local.roomCount === 0, 5000, 'reservations to expire');
    expect((await post(t.url, '/matchmake/joinOrCreate/decla.red', { playerName: 'late' })).status).toBe(200);
  });

  it('one address cannot fill the server: 60 joins at once get its 8 seats, others still join', async () => {
    t = await startTestGame({ botCount: 0, playerLimit: 1 }, {}, { maxRooms: 16, ...REAL_BUDGETS });
    const answers = await Promise.all(
      Array.from({ length: 60 }, () =>
        postFrom(t!.url, '/matchmake/joinOrCreate/decla.red', { playerName: 'x' }, '127.0.0.2'),
      ),
    );
    const ok = answers.filter((a) => a.status === 200).length;
    const refused = answers.filter((a) => a.status === 429);
    expect(ok).toBeLessThanOrEqual(8);
    expect(ok + refused.length).toBe(60);
    expect(t.game.budget.seats('127.0.0.2')).toBeLessThanOrEqual(8);
    expect(matchMaker.stats.local.roomCount).toBeLessThanOrEqual(8);
    const reasons = new Set(refused.map((a) => (JSON.parse(a.body) as { reason: string }).reason));
    expect([...reasons].every((r) => r === 'rate' || r === 'seats')).toBe(true);
    expect(Number(refused[0]?.headers['retry-after'])).toBeGreaterThan(0);
    // Readable by the game on another origin, as Colyseus' own answers are.
    expect(refused[0]?.headers['access-control-allow-origin']).toBe('*');
    // Another address is not held back by the first one's refusals.
    const other = await postFrom(
      t.url,
      '/matchmake/joinOrCreate/decla.red',
      { playerName: 'o' },
      '127.0.0.3',
    );
    expect(other.status).toBe(200);
  });

  it('gives one address its share of private rooms', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxPrivateRooms: 8, ...REAL_BUDGETS });
    const open = (from: string) =>
      postFrom(t!.url, '/matchmake/joinOrCreate/decla.red', { playerName: 'p', private: true }, from);
    const mine = [await open('127.0.0.2'), await open('127.0.0.2'), await open('127.0.0.2')];
    expect(mine.map((a) => a.status)).toEqual([200, 200, 429]);
    expect(JSON.parse(mine[2]?.body ?? '{}').error).toMatch(/private rooms open/);
    expect((await open('127.0.0.3')).status).toBe(200);
  });

  it('gives one address its share of room streams, the others theirs', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxStreamsPerIp: 2, maxStreams: 64 });
    const open: Array<{ status: number; close: () => void }> = [];
    const stream = (from: string) =>
      new Promise<{ status: number; close: () => void }>((resolve, reject) => {
        const req = request(`${t!.url}/rooms/stream`, { localAddress: from }, (res) => {
          res.on('data', () => {});
          resolve({ status: res.statusCode ?? 0, close: () => req.destroy() });
        });
        req.on('error', reject);
        req.end();
      });
    for (const from of ['127.0.0.2', '127.0.0.2', '127.0.0.2', '127.0.0.3']) open.push(await stream(from));
    expect(open.map((s) => s.status)).toEqual([200, 200, 429, 200]);
    open[0]?.close();
    // The slot comes back when the connection closes.
    await new Promise((resolve) => setTimeout(resolve, 200));
    const again = await stream('127.0.0.2');
    expect(again.status).toBe(200);
    for (const s of [...open, again]) s.close();
  });

  it('takes room options from the server only, whatever the client sends', async () => {
    t = await startTestGame({ botCount: 3, name: 'Server name', physicsRate: 200 });
    const sdk = new ColyseusSDK(t.url.replace('http', 'ws'));
    const client = await sdk.joinOrCreate('decla.red', {
      playerName: 'sneaky',
      botCount: 0,
      physicsRate: 20,
      worldSize: 1000,
      name: 'Hacked \u202e',
    });
    const room = matchMaker.getLocalRoomById(client.roomId) as unknown as GameRoom;
    expect(room.config).toMatchObject({
      botCount: 3,
      name: 'Server name',
      physicsRate: 200,
      worldSize: 8000,
    });
    await client.leave();
  });

  it('checks the characters of lobby names', () => {
    expect(resolveRoomOptions({ name: 'Café Zürich #2 (EU)' }).name).toBe('Café Zürich #2 (EU)');
    for (const name of [
      'evil\u202ename',
      'two\nlines',
      'zero\u200bwidth',
      'x\u0301\u0301\u0301',
      '<script>',
    ]) {
      expect(() => resolveRoomOptions({ name })).toThrow(/name may hold letters/);
    }
  });

  it('refuses the socket past the per-address cap and frees the slot when one leaves', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxSocketsPerIp: 3 });
    await t.game.openRoom();
    const sdk = new ColyseusSDK(t.url.replace('http', 'ws'));
    const joined = [];
    for (let i = 0; i < 3; i++) joined.push(await sdk.joinOrCreate('decla.red', { playerName: `p${i}` }));
    await expect(sdk.joinOrCreate('decla.red', { playerName: 'fourth' })).rejects.toThrow();
    await joined[0]?.leave();
    await new Promise((resolve) => setTimeout(resolve, 200));
    const again = await sdk.joinOrCreate('decla.red', { playerName: 'again' });
    expect(again.connection.isOpen).toBe(true);
    for (const room of [...joined.slice(1), again]) await room.leave();
  });
});
