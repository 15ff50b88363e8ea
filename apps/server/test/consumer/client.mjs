// Plays decla.red against the stranger's server with the published SDK: joins, reads state, fires a
// shot and waits for the server to report it; also talks to the stranger's own room. Prints one JSON line.
import { ColyseusSDK } from '@colyseus/sdk';
import { ClientMessage, ROOM_NAME, ServerMessage } from '@decla-red/game-core';

const sdk = new ColyseusSDK(`ws://127.0.0.1:${process.argv[2]}`);
const timeout = (ms, what) =>
  new Promise((_, reject) => setTimeout(() => reject(new Error(`timed out waiting for ${what}`)), ms));

const echo = await sdk.joinOrCreate('echo');
const echoed = new Promise((resolve) => echo.onMessage('echo', resolve));
echo.send('say', 'hello');

const room = await sdk.joinOrCreate(ROOM_NAME, { playerName: 'stranger' });
const welcome = await Promise.race([
  new Promise((resolve) => room.onMessage(ServerMessage.welcome, resolve)),
  timeout(10_000, 'welcome'),
]);
const shot = new Promise((resolve) =>
  room.onMessage(ServerMessage.events, (events) => {
    const mine = events.find((e) => e.type === 'shot' && e.shooterId === welcome.characterId);
    if (mine) resolve(mine);
  }),
);
room.onMessage('*', () => {});
room.send(ClientMessage.view, { width: 1920, height: 1080 });
room.send(ClientMessage.input, { seq: 1, moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: true });
const fired = await Promise.race([shot, timeout(10_000, 'the shot event')]);
// The projectile reaches the synchronised state with the next patch.
const projectile = new Promise((resolve) => {
  const check = () => room.state.projectiles.size > 0 && resolve(true);
  check();
  room.onStateChange(check);
});
await Promise.race([projectile, timeout(5_000, 'the projectile in the state')]);
const state = room.state;
const result = {
  echo: await Promise.race([echoed, timeout(5_000, 'echo')]),
  characterId: welcome.characterId,
  players: [...state.players.values()].map((p) => p.name),
  seesOwnCharacter: state.characters.has(welcome.characterId),
  shot: fired.type,
  projectiles: state.projectiles.size,
};
await room.leave();
await echo.leave();
console.log(JSON.stringify(result));
process.exit(0);
