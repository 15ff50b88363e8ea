import { ROOM_NAME } from '@decla-red/game-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { listRooms } from '../src/http/routes.js';
import { createGameRoom, startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame({ botCount: 0, reconnectSeconds: 20 });
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

describe('lobby count', () => {
  it('counts only connected players; those in their reconnect window apart', async () => {
    const room = await createGameRoom(ROOM_NAME);
    await t.colyseus.connectTo(room, { playerName: 'stays' });
    const gone = await t.colyseus.connectTo(room, { playerName: 'closed the tab' });
    const listed = async () => (await listRooms()).find((r) => r.roomId === room.roomId);
    await until(() => room.clients.length === 2, 3000, 'two joined');
    expect(await listed()).toMatchObject({ players: 2, reconnecting: 0 });
    // A tab closed without the leave handshake: the seat is kept for 20 s.
    gone.reconnection.enabled = false;
    gone.connection.close(3000, 'tab closed');
    await until(() => room.state.players.get(gone.sessionId)?.connected === false, 3000, 'drop noticed');
    let entry = await listed();
    for (let i = 0; i < 50 && entry?.reconnecting !== 1; i++) {
      await new Promise((r) => setTimeout(r, 20));
      entry = await listed();
    }
    expect(entry).toMatchObject({ players: 1, reconnecting: 1 });
  });
});
