import { matchMaker } from '@colyseus/core';
import { GameRoom } from '../src/room/GameRoom.js';
import { createGameServer } from '../src/server.js';
import { ClientFleet, runLevel } from './load.js';

const size = Number(process.argv[2] ?? 256);
const game = createGameServer({ room: { seed: 1 } });
game.server.define('s', GameRoom, { seed: 1, playerLimit: size, botCount: size, name: 's' });
const { url } = await game.listen(0, '127.0.0.1');
const fleet = new ClientFleet();
await fleet.ready;
let room: GameRoom | undefined;
const open = async () => {
  const id = (await matchMaker.handleCreateRoom('s', {})).roomId;
  room = matchMaker.getLocalRoomById(id) as unknown as GameRoom;
  return id;
};
const orig = GameRoom.prototype.onBeforePatch;
const level = await runLevel(open, fleet, url, 1, 32, 8000, 4000);
console.log(
  JSON.stringify({
    size,
    mean: level.bytesPerClientPerSec,
    p95: level.bytesPerClientP95,
    max: level.bytesPerClientMax,
    patchShare: level.patchShare,
    step: level.stepMedianMs,
  }),
);
void orig;
await fleet.close();
await game.close();
process.exit(0);
