import {
  END_CARD_SECONDS,
  MAX_REWIND_MS,
  PHYSICS_HZ,
  RESPAWN_SECONDS,
  SCORE_LIMIT,
  TEAM_DECLA,
  TEAM_RED,
  type Team,
  WORLD_SIZE,
} from '../rules/constants.js';
import { createBrain } from './bots.js';
import type { Character } from './character.js';
import { spawnRoundStart } from './round-start.js';
import type { SpawnState } from './spawn.js';

/** Options of {@link createSimulation}; every field has a decla.red default. */
export interface SimulationOptions {
  /** World and gameplay seed (uint32). @defaultValue 1 */
  seed?: number;
  /** Radius of the generated disc. @defaultValue 8000 */
  worldSize?: number;
  /** @defaultValue 1000 */
  scoreLimit?: number;
  /** Fixed physics rate. @defaultValue 200 */
  stepHz?: number;
  /** Bots kept in the room when no human plays; each human replaces one. @defaultValue 0 */
  botCount?: number;
  /** @defaultValue 6 */
  endCardSeconds?: number;
  /** @defaultValue 5 */
  respawnSeconds?: number;
  /**
   * Longest stretch one `advance` call catches up; time beyond it is dropped so a stalled server
   * does not spiral into ever longer catch-ups. Below it, chunking never changes results.
   * The server should pass e.g. 1000; tests and tools advance long stretches at once.
   * @defaultValue Infinity (no limit)
   */
  maxCatchUpMs?: number;
  /**
   * Longest rewind of a lag-compensated shot (its shooter's view age is clamped to this). Tests
   * raise it to show what an unbounded rewind would allow. @defaultValue {@link MAX_REWIND_MS}
   */
  maxRewindMs?: number;
}

/** Round progress. */
export interface RoundState {
  number: number;
  phase: 'playing' | 'ended';
  winner: Team | -1;
  /** Seconds left on the end card. */
  endsIn: number;
  /** Seed of the current world. */
  seed: number;
}

/** {@link SimulationOptions} with every default filled in. */
export function resolveOptions(options: SimulationOptions): Required<SimulationOptions> {
  return {
    seed: (options.seed ?? 1) >>> 0,
    worldSize: options.worldSize ?? WORLD_SIZE,
    scoreLimit: options.scoreLimit ?? SCORE_LIMIT,
    stepHz: options.stepHz ?? PHYSICS_HZ,
    botCount: options.botCount ?? 0,
    endCardSeconds: options.endCardSeconds ?? END_CARD_SECONDS,
    respawnSeconds: options.respawnSeconds ?? RESPAWN_SECONDS,
    maxCatchUpMs: options.maxCatchUpMs ?? Number.POSITIVE_INFINITY,
    maxRewindMs: options.maxRewindMs ?? MAX_REWIND_MS,
  };
}

/** What the round rules read and write of a simulation (a `Simulation` satisfies it). */
export interface RoundHost extends SpawnState {
  readonly options: Required<SimulationOptions>;
  readonly characters: readonly Character[];
  readonly scores: [number, number];
  readonly round: RoundState;
}

/** Ends the round (end card, `roundEnd` event) once a team reached the score limit. */
export function endRoundAtLimit(sim: RoundHost): void {
  const limit = sim.options.scoreLimit;
  if (sim.scores[TEAM_DECLA] < limit && sim.scores[TEAM_RED] < limit) return;
  const winner = sim.scores[TEAM_RED] > sim.scores[TEAM_DECLA] ? TEAM_RED : TEAM_DECLA;
  sim.round.phase = 'ended';
  sim.round.winner = winner;
  sim.round.endsIn = sim.options.endCardSeconds;
  sim.emit({ type: 'roundEnd', tick: sim.tick, winner, scores: [sim.scores[0], sim.scores[1]] });
}

/**
 * Starts round number + 1 on a world generated from `seed` (the caller set it): scores and
 * statistics reset, bots get new brains, everyone spawned spread over their team's half.
 */
export function resetRound(sim: RoundHost, seed: number): void {
  sim.scores[0] = 0;
  sim.scores[1] = 0;
  sim.round.number++;
  sim.round.phase = 'playing';
  sim.round.winner = -1;
  sim.round.endsIn = 0;
  sim.round.seed = seed;
  sim.emit({ type: 'roundStart', tick: sim.tick, round: sim.round.number, seed });
  for (const ch of sim.characters) {
    ch.kills = 0;
    ch.deaths = 0;
    ch.captures = 0;
    ch.alive = false;
    ch.nearby.length = 0;
    if (ch.bot !== null) ch.bot = createBrain(sim);
  }
  spawnRoundStart(sim);
}
