/**
 * `pnpm bench:server`: physics-step time against world size, players, bots and projectiles; bytes
 * per client per second; and a bounded load test of bot clients over real WebSockets on 127.0.0.1
 * that finds how many rooms of 16 clients this process sustains. Last line: one JSON object.
 */
import { matchMaker } from '@colyseus/core';
import { ROOM_NAME } from '@decla-red/game-core';
import { createLogger, setServerLogger } from '../src/lifecycle/logger.js';
import { GameRoom } from '../src/room/GameRoom.js';
import { createGameServer } from '../src/server.js';
import { BEFORE_PROFILE, CURRENT_PROFILE, MAIN_PROFILE } from './bandwidth-profiles.js';
import { ClientFleet, type LoadLevel, runLevel } from './load.js';
import { loadLevelTable } from './load-table.js';
import { reportModel, reportPhysics } from './offline.js';
import { table } from './stats.js';

const BUDGET_MS = 5 * 60_000;
/** Characters per room of the "room scale" rows (16: decla.red's default room, 256: its limit). */
const SCALE_SIZES = [16, 64, 256] as const;
const started = Date.now();
const left = () => BUDGET_MS - (Date.now() - started);
const quick = process.argv.includes('--quick');
// `--scale`: only the room-scale rows (16, 64, 256 characters), for iterating on bandwidth.
const scaleOnly = process.argv.includes('--scale');
// `--priority`: on a shared machine, raise this process's (and the client fleet's) scheduling
// priority for the bounded run so other load disturbs the event-loop figures less. Needs the
// right to renice; reported in the output either way.
let priority = 'normal';
if (process.argv.includes('--priority')) {
  try {
    (await import('node:os')).setPriority(-10);
    priority = 'raised (nice -10)';
  } catch {
    priority = 'normal (renice refused)';
  }
}

const [load1] = (await import('node:os')).loadavg();
console.log(
  `decla.red server benchmark (bounded to 5 minutes; --quick for a short run); load average ${load1?.toFixed(1)}\n`,
);
const { physics256, headline } = reportPhysics(scaleOnly ? 400 : quick ? 400 : 1500);
const { modelP95 } = reportModel(SCALE_SIZES, quick);

// Joins and leaves of hundreds of bench clients are not what is measured: warnings only.
setServerLogger(createLogger({ level: 'warn', format: 'json' }));
// Hundreds of clients from one address and a room count past the public defaults: capacity, not limits.
const game = createGameServer({
  room: { seed: 1 },
  ops: {
    maxSocketsPerIp: 1000,
    maxRooms: 256,
    matchmakeRate: 1000,
    matchmakeBurst: 10_000,
    maxPrivateRoomsPerIp: 256,
    maxStreamsPerIp: 10_000,
  },
});
// 32 humans + 32 bots: botCount 64 keeps max(0, 64 − humans) bots.
// The historical row keeps decla.red's 8000 world (rooms of 64 now get a bigger one by default).
game.server.define('bench-64', GameRoom, {
  seed: 1,
  playerLimit: 32,
  botCount: 64,
  worldSize: 8000,
  name: 'bench-64',
});
// Rooms at decla.red's scale with the default (scaled) world: 32 measured clients, bots for the rest.
for (const size of SCALE_SIZES) {
  game.server.define(`bench-scale-${size}`, GameRoom, {
    seed: 1,
    playerLimit: size,
    botCount: size,
    name: `bench-scale-${size}`,
  });
}
const { url } = await game.listen(0, '127.0.0.1');
const fleet = new ClientFleet();
await fleet.ready;
const openBench64 = async () => {
  const created = await matchMaker.handleCreateRoom('bench-64', {});
  return created.roomId;
};

let bytesLevel: LoadLevel | undefined;
if (!scaleOnly) {
  console.log('\nbytes per client: one room, 32 connected bot clients + 32 server bots, default world');
  const level = await runLevel(openBench64, fleet, url, 1, 32, quick ? 3000 : 8000);
  bytesLevel = level;
  console.log(
    table(
      [
        'clients',
        'bytes/client/s',
        'patch share',
        'step med ms',
        'step p99 ms',
        'patch med ms',
        'patch p99 ms',
        'loop p99 ms',
        'cpu cores',
      ],
      [
        [
          level.clients,
          level.bytesPerClientPerSec,
          level.patchShare,
          level.stepMedianMs,
          level.stepP99Ms,
          level.patchMedianMs,
          level.patchP99Ms,
          level.eventLoopP99Ms,
          level.cpuCores,
        ],
      ],
    ),
  );
}

console.log(
  '\nroom scale: up to 32 connected bot clients + server bots up to the size, default (scaled) world',
);
const scaleRows: { size: number; phase: string; level: LoadLevel }[] = [];
for (const size of SCALE_SIZES) {
  const open = async () => (await matchMaker.handleCreateRoom(`bench-scale-${size}`, {})).roomId;
  const clients = Math.min(32, size);
  // A fresh room measured from its first seconds (the clients join its running first round), then
  // another one after 4 s of warm-up, the stretch the model's `steady` rows model.
  const start = await runLevel(open, fleet, url, 1, clients, quick ? 2000 : 4000, 0);
  scaleRows.push({ size, phase: 'round start', level: start });
  scaleRows.push({
    size,
    phase: 'steady',
    level: await runLevel(open, fleet, url, 1, clients, quick ? 3000 : 8000, 4000),
  });
}
console.log(
  table(
    [
      'characters',
      'phase',
      'clients',
      'game s',
      'patches/s',
      'B/client/s mean',
      'p95',
      'max',
      'step med ms',
      'step p99 ms',
      'dropped',
    ],
    scaleRows.map(({ size, phase, level }) => [
      size,
      phase,
      level.clients,
      `${level.gameFromS.toFixed(1)}–${level.gameToS.toFixed(1)}`,
      level.patchesPerSecond,
      level.bytesPerClientPerSec,
      level.bytesPerClientP95,
      level.bytesPerClientMax,
      level.stepMedianMs,
      level.stepP99Ms,
      level.droppedSteps,
    ]),
  ),
);
// Where the bytes go: per client per second by frame kind (state patches, then each message type).
const kinds = [...new Set(scaleRows.flatMap(({ level }) => Object.keys(level.bytesPerClientByType)))].sort();
console.log(
  table(
    ['characters', 'phase', ...kinds],
    scaleRows.map(({ size, phase, level }) => [
      size,
      phase,
      ...kinds.map((k) => level.bytesPerClientByType[k] ?? 0),
    ]),
  ),
);
const scale = (size: number, phase = 'steady') =>
  scaleRows.find((r) => r.size === size && r.phase === phase)?.level;

if (!scaleOnly)
  console.log(`\nload test: rooms of 16 bot clients (${ROOM_NAME} defaults: 200 Hz physics, 20 Hz patches)`);
const levels: LoadLevel[] = [];
const ladder = scaleOnly ? [] : quick ? [2, 4] : [2, 4, 8, 12, 16, 20, 24, 28, 32];
let sustainedRooms = 0;
let failures = 0;
for (const rooms of ladder) {
  // Each level takes about 10 s plus connection time; stop before the budget runs out.
  if (left() < 25_000) {
    console.log(`(stopping before ${rooms} rooms: time budget)`);
    break;
  }
  const level = await runLevel(() => game.openRoom(), fleet, url, rooms, 16, quick ? 3000 : 5000);
  levels.push(level);
  console.log(
    `  ${rooms} rooms / ${level.clients} clients: loop p99 ${level.eventLoopP99Ms.toFixed(1)} ms, ` +
      `steps on time ${(level.worstStepRatio * 100).toFixed(1)} %, dropped ${level.droppedSteps}, ` +
      `${level.sustained ? 'sustained' : 'NOT sustained'}`,
  );
  // A shared machine can stall one level; two failures in a row end the search.
  if (level.sustained) {
    sustainedRooms = rooms;
    failures = 0;
  } else if (++failures >= 2) break;
}
if (levels.length > 0) console.log(`\n${loadLevelTable(levels)}`);

await fleet.close();
await game.close();
const summary = {
  stepMedianMs: Number(headline.medianMs.toFixed(4)),
  stepP99Ms: Number(headline.p99Ms.toFixed(4)),
  bytesPerClientPerSec: bytesLevel ? Math.round(bytesLevel.bytesPerClientPerSec) : null,
  bytesPerClientP95At16: Math.round(scale(16)?.bytesPerClientP95 ?? Number.NaN),
  bytesPerClientP95At64: Math.round(scale(64)?.bytesPerClientP95 ?? Number.NaN),
  bytesPerClientP95At256: Math.round(scale(256)?.bytesPerClientP95 ?? Number.NaN),
  roundStartBytesPerClientP95: Object.fromEntries(
    SCALE_SIZES.map((size) => [
      size,
      Math.round(scale(size, 'round start')?.bytesPerClientP95 ?? Number.NaN),
    ]),
  ),
  modelP95: Object.fromEntries(
    SCALE_SIZES.map((size) => [
      size,
      {
        before: modelP95(size, BEFORE_PROFILE),
        main: modelP95(size, MAIN_PROFILE),
        now: modelP95(size, CURRENT_PROFILE),
        roundStartMain: modelP95(size, MAIN_PROFILE, 'round start'),
        roundStartNow: modelP95(size, CURRENT_PROFILE, 'round start'),
        battleNow: modelP95(size, CURRENT_PROFILE, 'battle'),
      },
    ]),
  ),
  physicsStepMedianMsAt256: Number((physics256?.medianMs ?? Number.NaN).toFixed(4)),
  stepMedianMsAt256: Number((scale(256)?.stepMedianMs ?? Number.NaN).toFixed(4)),
  sustainedRooms,
  testedRooms: levels.at(-1)?.rooms ?? 0,
  // CPU-normalised estimate from the largest sustained level: rooms per fully busy core.
  roomsPerCoreEstimate: (() => {
    const last = levels.filter((l) => l.sustained).at(-1) ?? levels.at(-1);
    return last && last.cpuCores > 0 ? Math.round(last.rooms / last.cpuCores) : null;
  })(),
  loadAverage: Number(load1?.toFixed(1)),
  priority,
  targets: {
    stepMedianMs: '< 2',
    bytesPerClientPerSec: '< 12000',
    bytesPerClientP95At64: '< 12000',
    bytesPerClientP95At256: '< 20000',
    stepMedianMsAt256: '< 4',
    sustainedRooms: '>= 16',
  },
  durationS: Math.round((Date.now() - started) / 1000),
};
console.log(`\n${JSON.stringify(summary)}`);
process.exit(0);
