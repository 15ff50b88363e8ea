import { type BotState, stepBot } from './bots.js';
import { type CombatState, stepProjectiles, stepShooting } from './combat.js';
import { awardPlanetPoints, type ConquestState, stepConquest } from './conquest.js';
import { separateCharacters } from './contacts.js';
import { stepCharacter } from './physics.js';
import { endRoundAtLimit, type RoundHost } from './round.js';
import { spawnCharacter } from './spawn.js';

/** What one playing step reads and writes (a `Simulation` satisfies it). */
export type PlayingState = BotState & CombatState & ConquestState & RoundHost;

/**
 * One fixed step of a round in play, in order: bots decide, each living character moves and
 * shoots (the dead count down to their respawn), bodies are pushed apart, projectiles fly and hit,
 * planets change hands, points are awarded when `awardPoints`, and the round ends at the score
 * limit. `counts` is the per-planet scratch of `stepConquest`.
 */
export function stepPlaying(sim: PlayingState, dt: number, counts: Int32Array, awardPoints: boolean): void {
  for (const ch of sim.characters) if (ch.bot !== null) stepBot(sim, ch, dt);
  for (const ch of sim.characters) {
    if (ch.alive) {
      stepCharacter(sim.world, ch, dt);
      stepShooting(sim, ch, dt);
    } else {
      ch.respawnIn -= dt;
      if (ch.respawnIn <= 0) spawnCharacter(sim, ch);
    }
  }
  separateCharacters(sim.characters);
  stepProjectiles(sim, dt);
  stepConquest(sim, dt, counts);
  if (awardPoints) awardPlanetPoints(sim);
  endRoundAtLimit(sim);
}
