// A stranger's Colyseus 0.18 server: their own room beside decla.red's GameRoom, installed from the
// packed tarballs. Prints `port <n>` once listening; stops on SIGTERM.
import { defineRoom, defineServer, Room } from '@colyseus/core';
import { WebSocketTransport } from '@colyseus/ws-transport';
import { ROOM_NAME } from '@decla-red/game-core';
import { GameRoom, installRoutes } from '@decla-red/server';

class EchoRoom extends Room {
  onCreate() {
    this.onMessage('say', (client, text) => client.send('echo', `${client.sessionId}: ${text}`));
  }
}

const server = defineServer({
  transport: new WebSocketTransport(),
  greet: false,
  rooms: {
    echo: defineRoom(EchoRoom),
    [ROOM_NAME]: defineRoom(GameRoom, { name: 'stranger arena', botCount: 0, scoreLimit: 500 }),
  },
  express: (app) => installRoutes(app, { gameDir: null, docsDir: null, serverName: 'stranger arena' }),
});
await server.listen(0, '127.0.0.1');
console.log(`port ${server.transport.server.address().port}`);
