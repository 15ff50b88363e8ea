/**
 * Child process of the load test: bot clients over real WebSockets. Driven by IPC messages from
 * bench/load.ts so their CPU use does not pollute the server's event-loop measurement.
 */
import { ColyseusSDK, type Room } from '@colyseus/sdk';

type Command =
  | { type: 'connect'; url: string; rooms: { roomId: string; clients: number }[] }
  | { type: 'disconnect' }
  | { type: 'exit' };

const rooms: Room[] = [];
const timers: NodeJS.Timeout[] = [];
let serial = 0;

/** A client that wanders and shoots like a restless player: a new input every 100 ms. */
async function botClient(sdk: ColyseusSDK, roomId: string): Promise<void> {
  const room = await sdk.joinById(roomId, { playerName: `load ${serial++}` });
  for (const type of ['welcome', 'events', 'directions', 'minimap', 'rejected'])
    room.onMessage(type, () => {});
  room.onStateChange(() => {});
  room.send('view', { width: 3840, height: 2160 });
  let heading = Math.random() * Math.PI * 2;
  let seq = 0;
  timers.push(
    setInterval(() => {
      heading += (Math.random() - 0.5) * 0.8;
      room.send('input', {
        seq: seq++,
        moveX: Math.cos(heading),
        moveY: Math.sin(heading),
        aimX: Math.cos(heading + 1),
        aimY: Math.sin(heading + 1),
        shoot: Math.random() < 0.5,
      });
    }, 100),
  );
  rooms.push(room);
}

process.on('message', async (command: Command) => {
  if (command.type === 'connect') {
    const sdk = new ColyseusSDK(command.url.replace('http', 'ws'));
    let failed = 0;
    await Promise.all(
      command.rooms.map(async ({ roomId, clients }) => {
        for (let i = 0; i < clients; i++) await botClient(sdk, roomId).catch(() => failed++);
      }),
    );
    process.send?.({ type: 'connected', count: rooms.length, failed });
  } else if (command.type === 'disconnect') {
    for (const timer of timers.splice(0)) clearInterval(timer);
    await Promise.all(rooms.splice(0).map((room) => room.leave(true).catch(() => 0)));
    process.send?.({ type: 'disconnected' });
  } else {
    process.exit(0);
  }
});
process.send?.({ type: 'ready' });
