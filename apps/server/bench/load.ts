import { type ChildProcess, fork } from 'node:child_process';
import { monitorEventLoopDelay } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';
import { matchMaker } from '@colyseus/core';
import type { GameRoom } from '../src/room/GameRoom.js';
import { percentile, sleep } from './stats.js';

/** Result of one load level: `rooms` rooms of `clientsPerRoom` connected bot clients. */
export interface LoadLevel {
  rooms: number;
  clients: number;
  failedJoins: number;
  eventLoopP99Ms: number;
  stepMedianMs: number;
  stepP99Ms: number;
  /** Steps run / steps due over the window, worst room (1 = on time). */
  worstStepRatio: number;
  droppedSteps: number;
  bytesPerClientPerSec: number;
  /** Per-client bytes per second over the window: the 95th percentile client, and the worst. */
  bytesPerClientP95: number;
  bytesPerClientMax: number;
  /** Fraction of the bytes that were state patches (the rest: events, directions, welcome). */
  patchShare: number;
  /** Bytes per client per second by frame kind: `patch`, `state`, or the message type. */
  bytesPerClientByType: Record<string, number>;
  /** Wall time of one room's patch (sync, views, encoding, sending), median and p99. */
  patchMedianMs: number;
  patchP99Ms: number;
  /** Patches per second each room actually sent (20 when the machine keeps up; bytes/s scale with it). */
  patchesPerSecond: number;
  /** Game time of the first room when the window opened and closed, seconds since its first step. */
  gameFromS: number;
  gameToS: number;
  /** Server process CPU over the window, in cores (1 = one core busy). */
  cpuCores: number;
  sustained: boolean;
}

type Reply = { type: string; count?: number; failed?: number };

/** The bot-client child process and a promise-based request on top of its IPC channel. */
export class ClientFleet {
  private readonly child: ChildProcess;
  private waiting: ((reply: Reply) => void) | null = null;
  readonly ready: Promise<Reply>;

  constructor() {
    const script = fileURLToPath(new URL('./clients.ts', import.meta.url));
    const tsconfig = fileURLToPath(new URL('../tsconfig.tsx.json', import.meta.url));
    // Same loader as the parent (tsx), so the child runs from source too.
    this.child = fork(script, [], {
      execArgv: ['--import', 'tsx', '--conditions=source'],
      env: { ...process.env, TSX_TSCONFIG_PATH: tsconfig },
      stdio: ['ignore', 'inherit', 'inherit', 'ipc'],
    });
    // The fleet shares the parent's priority (see --priority in run.ts).
    if (this.child.pid !== undefined) {
      try {
        const os = process.getBuiltinModule('node:os');
        os.setPriority(this.child.pid, os.getPriority());
      } catch {
        // Keep the default priority.
      }
    }
    this.child.on('message', (reply: Reply) => {
      const resolve = this.waiting;
      this.waiting = null;
      resolve?.(reply);
    });
    this.ready = new Promise((resolve) => {
      this.waiting = resolve;
    });
  }

  request(command: object, timeoutMs = 60_000): Promise<Reply> {
    return new Promise((resolve, reject) => {
      const timer = setTimeout(
        () => reject(new Error(`client fleet timed out on ${JSON.stringify(command)}`)),
        timeoutMs,
      );
      this.waiting = (reply) => {
        clearTimeout(timer);
        resolve(reply);
      };
      this.child.send(command);
    });
  }

  async close(): Promise<void> {
    if (this.child.exitCode !== null) return;
    const exited = new Promise((resolve) => this.child.once('exit', resolve));
    this.child.send({ type: 'exit' });
    await Promise.race([exited, sleep(3000)]);
    if (this.child.exitCode === null) this.child.kill('SIGKILL');
  }
}

/**
 * Runs one level: opens `rooms` rooms, connects `clientsPerRoom` clients to each, lets them play
 * for `warmupMs`, then measures for `windowMs`: event-loop delay, step timing, on-time steps, bytes.
 */
/** Colyseus' frame codes: a message (`ROOM_DATA`), the full state and a patch. */
const FRAME_MESSAGE = 13;
const FRAME_STATE = new Map([
  [14, 'state'],
  [15, 'patch'],
]);

/**
 * Adds every frame sent to `client` to `into` under its kind: `patch`, `state`, or the message type
 * (msgpack fixstr right after the code), so the benchmark shows where the bytes go.
 */
function countByType(
  client: { raw: (data: Uint8Array, ...rest: never[]) => void },
  into: Map<string, number>,
) {
  const raw = client.raw.bind(client);
  client.raw = (data, ...rest) => {
    const code = (data[0] ?? 0) & 31;
    let kind = FRAME_STATE.get(code) ?? `code ${code}`;
    const head = data[1] ?? 0;
    if (code === FRAME_MESSAGE && (head & 0xe0) === 0xa0) {
      kind = new TextDecoder().decode(data.subarray(2, 2 + (head & 0x1f)));
    }
    into.set(kind, (into.get(kind) ?? 0) + data.byteLength);
    raw(data, ...rest);
  };
}

export async function runLevel(
  open: () => Promise<string>,
  fleet: ClientFleet,
  url: string,
  rooms: number,
  clientsPerRoom: number,
  windowMs: number,
  warmupMs = 2000,
): Promise<LoadLevel> {
  const ids: string[] = [];
  for (let i = 0; i < rooms; i++) ids.push(await open());
  const live = ids.map((id) => matchMaker.getLocalRoomById(id) as unknown as GameRoom);
  const joined = await fleet.request({
    type: 'connect',
    url,
    rooms: ids.map((roomId) => ({ roomId, clients: clientsPerRoom })),
  });
  await sleep(warmupMs);
  const patchTimes: number[] = [];
  for (const room of live) {
    const original = room.broadcastPatch.bind(room);
    room.broadcastPatch = () => {
      const t0 = performance.now();
      const result = original();
      patchTimes.push(performance.now() - t0);
      return result;
    };
  }
  const byType = new Map<string, number>();
  for (const room of live) for (const client of room.clients) countByType(client, byType);
  const histogram = monitorEventLoopDelay({ resolution: 5 });
  for (const room of live) room.stepClock.drain();
  const ticksBefore = live.map((room) => room.sim.tick);
  const droppedBefore = live.reduce((sum, room) => sum + room.stepClock.droppedSteps, 0);
  const bytesBefore = live.map((room) => room.sentBytesPerClient().reduce((a, b) => a + b, 0));
  const bySessionBefore = live.map((room) => room.sentBytesBySession());
  const kindBefore = live.map((room) => room.sentBytesByKind());
  patchTimes.length = 0;
  const cpuBefore = process.cpuUsage();
  const started = performance.now();
  histogram.enable();
  await sleep(windowMs);
  histogram.disable();
  const elapsedS = (performance.now() - started) / 1000;
  const cpu = process.cpuUsage(cpuBefore);
  const cpuCores = (cpu.user + cpu.system) / 1e6 / elapsedS;
  const patches = [...patchTimes];
  const stepTimes: number[] = [];
  let worstRatio = Number.POSITIVE_INFINITY;
  let bytes = 0;
  let clients = 0;
  live.forEach((room, i) => {
    for (const t of room.stepClock.drain().stepMs) stepTimes.push(t);
    const due = elapsedS * room.config.physicsRate;
    worstRatio = Math.min(worstRatio, (room.sim.tick - (ticksBefore[i] ?? 0)) / due);
    const perClient = room.sentBytesPerClient();
    clients += perClient.length;
    bytes += perClient.reduce((a, b) => a + b, 0) - (bytesBefore[i] ?? 0);
  });
  // Each client's own rate, so a crowded spot shows up instead of vanishing in the average.
  const perClientRates: number[] = [];
  live.forEach((room, i) => {
    for (const [id, sent] of room.sentBytesBySession()) {
      const before = bySessionBefore[i]?.get(id);
      if (before !== undefined) perClientRates.push((sent - before) / elapsedS);
    }
  });
  let patchBytes = 0;
  live.forEach((room, i) => {
    patchBytes += room.sentBytesByKind().patch - (kindBefore[i]?.patch ?? 0);
  });
  const droppedSteps = live.reduce((sum, room) => sum + room.stepClock.droppedSteps, 0) - droppedBefore;
  const eventLoopP99Ms = histogram.percentile(99) / 1e6;
  const gameTicksAfter = live[0]?.sim.tick ?? 0;
  await fleet.request({ type: 'disconnect' });
  for (const room of live) await room.disconnect().catch(() => undefined);
  const level: LoadLevel = {
    rooms,
    clients,
    failedJoins: joined.failed ?? 0,
    eventLoopP99Ms,
    stepMedianMs: percentile(stepTimes, 50),
    stepP99Ms: percentile(stepTimes, 99),
    worstStepRatio: worstRatio,
    droppedSteps,
    bytesPerClientPerSec: clients > 0 ? bytes / clients / elapsedS : 0,
    bytesPerClientP95: percentile(perClientRates, 95),
    bytesPerClientMax: percentile(perClientRates, 100),
    patchShare: bytes > 0 ? patchBytes / bytes : 0,
    bytesPerClientByType: Object.fromEntries(
      [...byType].map(([type, n]) => [type, clients > 0 ? Math.round(n / clients / elapsedS) : 0]),
    ),
    patchMedianMs: percentile(patches, 50),
    patchP99Ms: percentile(patches, 99),
    patchesPerSecond: patches.length / elapsedS / Math.max(1, rooms),
    gameFromS: (ticksBefore[0] ?? 0) / (live[0]?.config.physicsRate ?? 1),
    gameToS: gameTicksAfter / (live[0]?.config.physicsRate ?? 1),
    cpuCores,
    sustained: false,
  };
  // "No step falls behind": nothing dropped and every room ran (almost) every step due.
  level.sustained =
    level.failedJoins === 0 &&
    clients === rooms * clientsPerRoom &&
    droppedSteps === 0 &&
    worstRatio >= 0.97 &&
    eventLoopP99Ms < 25;
  return level;
}
