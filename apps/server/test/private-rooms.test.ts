import { matchMaker } from '@colyseus/core';
import { ColyseusSDK, type Room } from '@colyseus/sdk';
import type { WelcomeMessage } from '@decla-red/game-core';
import { afterEach, describe, expect, it } from 'vitest';
import { listRooms } from '../src/http/routes.js';
import { startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame | undefined;
const open: Room[] = [];
afterEach(async () => {
  // leave() on a room already left never settles: only the open ones.
  const stillOpen = open.splice(0).filter((room) => room.connection.isOpen);
  await Promise.all(stillOpen.map((room) => room.leave().catch(() => {})));
  await t?.game.close();
  t = undefined;
});

const sdkOf = (game: TestGame) => new ColyseusSDK(game.url.replace('http', 'ws'));
async function enter(game: TestGame, how: 'private' | 'public' | string): Promise<Room> {
  const sdk = sdkOf(game);
  const room =
    how === 'private'
      ? await sdk.joinOrCreate('decla.red', { playerName: 'host', private: true })
      : how === 'public'
        ? await sdk.joinOrCreate('decla.red', { playerName: 'public' })
        : await sdk.joinById(how, { playerName: 'friend' });
  open.push(room);
  return room;
}

describe('private rooms by code', () => {
  it('opens a new hidden room that listings and joinOrCreate skip, and joinById (the code) enters', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxRooms: 4, maxPrivateRooms: 2 });
    const lobbyRoom = await t.game.openRoom();
    // The public room has free seats; a private request still gets a room of its own.
    const hostRoom = await enter(t, 'private');
    expect(hostRoom.roomId).not.toBe(lobbyRoom);
    expect((await matchMaker.getRoomById(hostRoom.roomId))?.private).toBe(true);
    expect((await listRooms()).map((r) => r.roomId)).toEqual([lobbyRoom]);
    const listed = (await (await fetch(`${t.url}/rooms`)).json()) as { roomId: string }[];
    expect(listed.map((r) => r.roomId)).toEqual([lobbyRoom]);
    // Quick play never lands in it, even when it is the emptiest room.
    for (let i = 0; i < 3; i++) expect((await enter(t, 'public')).roomId).toBe(lobbyRoom);
    // The code does.
    const friend = await enter(t, hostRoom.roomId);
    expect(friend.roomId).toBe(hostRoom.roomId);
    // The friend is told the room is private (its HUD says so), a quick player that theirs is not.
    const welcomeOf = (room: Room) =>
      new Promise<WelcomeMessage>((resolve) => room.onMessage('welcome', resolve));
    const [friendWelcome, publicWelcome] = await Promise.all([
      welcomeOf(friend),
      welcomeOf(await enter(t, 'public')),
    ]);
    expect(friendWelcome.privateRoom).toBe(true);
    expect(publicWelcome.privateRoom).toBe(false);
    await until(
      () => matchMaker.getLocalRoomById(hostRoom.roomId)?.clients.length === 2,
      3000,
      'both seated',
    );
  });

  it('holds private rooms to --max-private-rooms; public play keeps working; an empty one frees its slot', async () => {
    t = await startTestGame(
      { botCount: 0 },
      {},
      { maxRooms: 3, maxPrivateRooms: 1, seatReservationSeconds: 1 },
    );
    const first = await enter(t, 'private');
    await expect(enter(t, 'private')).rejects.toThrow(/no private room free.*at most 1/);
    expect((await enter(t, 'public')).roomId).not.toBe(first.roomId);
    await first.leave();
    await until(() => matchMaker.getLocalRoomById(first.roomId) === undefined, 5000, 'empty room to close');
    expect((await enter(t, 'private')).roomId).not.toBe(first.roomId);
  });

  it('refuses privacy where it is off instead of seating the player in a public room', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxPrivateRooms: 0 });
    await t.game.openRoom();
    await expect(enter(t, 'private')).rejects.toThrow(/private rooms are not offered/);
  });

  it('ignores `private` outside joinOrCreate and anything but `true`', async () => {
    t = await startTestGame({ botCount: 0 }, {}, { maxRooms: 4, maxPrivateRooms: 2 });
    const lobbyRoom = await t.game.openRoom();
    const sdk = sdkOf(t);
    const viaJoin = await sdk.join('decla.red', { playerName: 'a', private: true });
    const notTrue = await sdk.joinOrCreate('decla.red', { playerName: 'b', private: 'yes' });
    open.push(viaJoin, notTrue);
    expect([viaJoin.roomId, notTrue.roomId]).toEqual([lobbyRoom, lobbyRoom]);
    expect((await matchMaker.getRoomById(lobbyRoom))?.private).toBe(false);
    // A raw POST cannot smuggle `private` into a public room either.
    const answer = await fetch(`${t.url}/matchmake/joinById/${lobbyRoom}`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ playerName: 'c', private: true }),
    });
    expect(answer.status).toBe(200);
    expect((await matchMaker.getRoomById(lobbyRoom))?.private).toBe(false);
  });
});
