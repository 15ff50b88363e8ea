import { matchMaker } from '@colyseus/core';
import { ColyseusSDK } from '@colyseus/sdk';
import { afterEach, describe, expect, it } from 'vitest';
import { resolveRoomOptions } from '../src/config/room-options.js';
import type { GameRoom } from '../src/room/GameRoom.js';
import { startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame | undefined;
afterEach(async () => {
  await t?.game.close();
  t = undefined;
});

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

  it('opens rooms through joinOrCreate only up to the room limit; unused seats expire', async () => {
    t = await startTestGame({ botCount: 0, playerLimit: 1 }, {}, { maxRooms: 3, seatReservationSeconds: 1 });
    let most = 0;
    const watch = setInterval(() => {
      most = Math.max(most, matchMaker.stats.local.roomCount);
    }, 2);
    const answers = await Promise.all(
      Array.from({ length: 60 }, () =>
        post(t!.url, '/matchmake/joinOrCreate/decla.red', { playerName: 'x' }),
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
    const refusal = (await full[0]?.json()) as { error?: string } | undefined;
    expect(refusal?.error).toMatch(/server full.*3 rooms/);
    // Nobody connected with those seats: they lapse, the empty rooms close, the slots come back.
    await until(() => matchMaker.stats.local.roomCount === 0, 5000, 'reservations to expire');
    expect((await post(t.url, '/matchmake/joinOrCreate/decla.red', { playerName: 'late' })).status).toBe(200);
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
