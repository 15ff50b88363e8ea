/**
 * The benchmark's offline parts (no sockets): physics step time over the game-core bench matrix,
 * and the bandwidth model (bench/bandwidth.ts) of every profile on identical simulated games, so
 * their comparison holds however loaded the machine is. Both print their tables.
 */
import { type ModelWindow, modelBandwidth } from './bandwidth.js';
import {
  type BandwidthProfile,
  BEFORE_PROFILE,
  CURRENT_PROFILE,
  MAIN_PROFILE,
} from './bandwidth-profiles.js';
import { physicsMatrix } from './physics.js';
import { table } from './stats.js';

/** Physics step time rows (`steps` fixed steps each), printed as a table. */
export function reportPhysics(steps: number) {
  console.log('physics step time, game-core bench scenario (humans wander and shoot; bots by rule table)');
  const physics = physicsMatrix(steps);
  const physics256 = physics.find((r) => r.players + r.bots === 256);
  console.log(
    table(
      ['world', 'players', 'bots', 'kept proj.', 'live proj.', 'median ms', 'p99 ms'],
      physics.map((r) => [
        r.worldSize,
        r.players,
        r.bots,
        r.projectiles,
        r.liveProjectiles,
        r.medianMs,
        r.p99Ms,
      ]),
    ),
  );
  const headline = physics[0];
  if (!headline) throw new Error('no physics result');
  return { physics, physics256, headline };
}

/** Bandwidth model rows at each room size, printed as a table; `p95(size, profile, phase)` reads them. */
export function reportModel(sizes: readonly number[], quick: boolean) {
  // Bandwidth model (bench/bandwidth.ts): every profile on the identical simulated games, so the
  // comparison holds however loaded the machine is. `steady` measures the stretch the real-socket
  // rows measure (their game-time window is printed with them); `round start` the first seconds,
  // when both teams still stand in their spawn crowds (every round starts so).
  const seeds = quick ? [1] : [1, 2, 3];
  const STEADY: ModelWindow = { warmupSeconds: 5, seconds: 8, seeds };
  const ROUND_START: ModelWindow = { warmupSeconds: 1, seconds: 4, seeds };
  // `battle`: later in the round, when the squads have met along the front and fight (kills/min shows it).
  const BATTLE: ModelWindow = { warmupSeconds: 40, seconds: 8, seeds };
  console.log(
    `\nbandwidth model: seeds ${seeds.join(', ')} pooled; steady = game seconds ${STEADY.warmupSeconds}–${STEADY.warmupSeconds + STEADY.seconds}, ` +
      `round start = ${ROUND_START.warmupSeconds}–${ROUND_START.warmupSeconds + ROUND_START.seconds}, ` +
      `battle = ${BATTLE.warmupSeconds}–${BATTLE.warmupSeconds + BATTLE.seconds}; up to 32 clients wander and shoot, bots for the rest`,
  );
  const MODEL_RUNS = [
    { profile: BEFORE_PROFILE, window: STEADY, phase: 'steady' },
    { profile: MAIN_PROFILE, window: STEADY, phase: 'steady' },
    { profile: CURRENT_PROFILE, window: STEADY, phase: 'steady' },
    { profile: MAIN_PROFILE, window: ROUND_START, phase: 'round start' },
    { profile: CURRENT_PROFILE, window: ROUND_START, phase: 'round start' },
    { profile: CURRENT_PROFILE, window: BATTLE, phase: 'battle' },
  ] as const;
  const modelRows = sizes.flatMap((size) =>
    MODEL_RUNS.map(({ profile, window, phase }) => ({
      phase,
      ...modelBandwidth(profile, size, Math.min(32, size), window),
    })),
  );
  const modelKinds = [...new Set(modelRows.flatMap((r) => Object.keys(r.byKind)))].sort();
  console.log(
    table(
      [
        'characters',
        'phase',
        'profile',
        'mean B/s',
        'p95 B/s',
        'max B/s',
        'p95 / main',
        'kills/min',
        ...modelKinds,
      ],
      modelRows.map((r) => {
        const main = modelRows.find(
          (b) => b.characters === r.characters && b.phase === r.phase && b.profile === MAIN_PROFILE.name,
        );
        return [
          r.characters,
          r.phase,
          r.profile,
          r.mean,
          r.p95,
          r.max,
          main ? r.p95 / main.p95 : '',
          r.killsPerMinute,
          ...modelKinds.map((k) => r.byKind[k] ?? 0),
        ];
      }),
    ),
  );
  const modelP95 = (size: number, profile: BandwidthProfile, phase = 'steady') =>
    Math.round(
      modelRows.find((r) => r.characters === size && r.phase === phase && r.profile === profile.name)?.p95 ??
        Number.NaN,
    );
  return { modelRows, modelP95 };
}
