import type { AddressInfo } from 'node:net';
import { defineRoom, defineServer, matchMaker } from '@colyseus/core';
import { ColyseusSDK } from '@colyseus/sdk';
import { WebSocketTransport } from '@colyseus/ws-transport';
import { ROOM_NAME } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { GameRoom, installRoutes } from '../src/index.js';

describe('hosting the room in your own Colyseus server (README example)', () => {
  it('works with defineServer + defineRoom', async () => {
    const server = defineServer({
      transport: new WebSocketTransport(),
      greet: false,
      gracefullyShutdown: false,
      rooms: {
        [ROOM_NAME]: defineRoom(GameRoom, { name: 'my arena', botCount: 3, scoreLimit: 500 }),
      },
      express: (app) => {
        installRoutes(app, { gameDir: null, docsDir: null, serverName: 'my arena' });
      },
    });
    await server.listen(0, '127.0.0.1');
    try {
      const { port } = server.transport.server!.address() as AddressInfo;
      const sdk = new ColyseusSDK(`ws://127.0.0.1:${port}`);
      // A client naming room options it should not pick: the host's definition is all that counts.
      const room = await sdk.joinOrCreate(ROOM_NAME, {
        playerName: 'host',
        name: 'pwned',
        botCount: 0,
        physicsRate: 20,
      });
      const rooms = (await (await fetch(`http://127.0.0.1:${port}/rooms`)).json()) as {
        name: string;
        bots: number;
      }[];
      expect(rooms.map((r) => r.name)).toEqual(['my arena']);
      const hosted = matchMaker.getLocalRoomById(room.roomId) as unknown as GameRoom;
      expect(hosted.config).toMatchObject({
        name: 'my arena',
        botCount: 3,
        scoreLimit: 500,
        physicsRate: 200,
      });
      await room.leave();
    } finally {
      await server.gracefullyShutdown(false);
    }
  });

  it('refuses invalid options with every problem listed', async () => {
    const room = new GameRoom();
    expect(() => room.onCreate({ botCount: -1, patchRate: 1000 })).toThrow(
      /botCount must be between 0 and 256[\s\S]*patchRate must be between 1 and 60/,
    );
  });
});
