import type { LoadLevel } from './load.js';
import { table } from './stats.js';

/** The load test's levels as one table: rooms, clients, timing, CPU, bytes and whether it held. */
export function loadLevelTable(levels: readonly LoadLevel[]): string {
  return table(
    [
      'rooms',
      'clients',
      'failed',
      'loop p99 ms',
      'step med',
      'step p99',
      'patch med',
      'patch p99',
      'cpu',
      'on time',
      'dropped',
      'B/client/s',
      'ok',
    ],
    levels.map((l) => [
      l.rooms,
      l.clients,
      l.failedJoins,
      l.eventLoopP99Ms,
      l.stepMedianMs,
      l.stepP99Ms,
      l.patchMedianMs,
      l.patchP99Ms,
      l.cpuCores,
      l.worstStepRatio,
      l.droppedSteps,
      l.bytesPerClientPerSec,
      l.sustained ? 'yes' : 'no',
    ]),
  );
}
