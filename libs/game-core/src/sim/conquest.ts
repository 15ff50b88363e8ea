import {
  CONQUEST_DECAY,
  CONQUEST_RATE,
  NEUTRAL_BAND,
  POINTS_PER_PLANET,
  TEAM_DECLA,
  TEAM_RED,
  type Team,
} from '../rules/constants.js';
import type { Character } from './character.js';
import type { SimEvent } from './events.js';
import type { World } from './world.js';

/** What conquest reads and changes (a `Simulation` is one); tests pass their own. */
export interface ConquestState {
  readonly world: Pick<World, 'planets'>;
  readonly characters: readonly Character[];
  /** Scores by team index. */
  readonly scores: [number, number];
  readonly tick: number;
  emit(event: SimEvent): void;
}

/** Owner for an ownership value: neutral while |o − 0.5| < 0.1. */
export function ownerOf(ownership: number): Team | -1 {
  if (Math.abs(ownership - 0.5) < NEUTRAL_BAND) return -1;
  return ownership < 0.5 ? TEAM_DECLA : TEAM_RED;
}

/**
 * Conquest: every character standing on a planet moves its ownership toward its team by 0.5/4
 * per second (decla toward 0, red toward 1; opposite teams cancel); a planet nobody stands on
 * drifts back toward neutral by 0.5/24 per second.
 */
export function stepConquest(sim: ConquestState, dt: number, counts: Int32Array): void {
  counts.fill(0);
  for (const ch of sim.characters) {
    if (!ch.alive || ch.planetId < 0) continue;
    const k = ch.planetId * 2 + ch.team;
    counts[k] = (counts[k] ?? 0) + 1;
  }
  for (const planet of sim.world.planets) {
    const decla = counts[planet.id * 2] as number;
    const red = counts[planet.id * 2 + 1] as number;
    let o = planet.ownership;
    if (decla + red > 0) {
      o += (red - decla) * CONQUEST_RATE * dt;
    } else if (o > 0.5) {
      o = Math.max(0.5, o - CONQUEST_DECAY * dt);
    } else if (o < 0.5) {
      o = Math.min(0.5, o + CONQUEST_DECAY * dt);
    }
    planet.ownership = Math.min(1, Math.max(0, o));
    const owner = ownerOf(planet.ownership);
    if (owner !== planet.owner) {
      if (owner !== -1) creditCapture(sim, planet.id, owner);
      sim.emit({
        type: 'captured',
        tick: sim.tick,
        planetId: planet.id,
        team: owner,
        previous: planet.owner,
      });
      planet.owner = owner;
    }
  }
}

/** Counts a capture for every living character of `team` standing on the planet. */
function creditCapture(sim: ConquestState, planetId: number, team: Team): void {
  for (const ch of sim.characters)
    if (ch.alive && ch.planetId === planetId && ch.team === team) ch.captures++;
}

/** Gives each owned planet's team one point (called every 1.5 s of simulated time). */
export function awardPlanetPoints(sim: ConquestState): void {
  for (const planet of sim.world.planets) {
    if (planet.owner === -1) continue;
    sim.scores[planet.owner] += POINTS_PER_PLANET;
    sim.emit({
      type: 'point',
      tick: sim.tick,
      planetId: planet.id,
      team: planet.owner,
      amount: POINTS_PER_PLANET,
    });
  }
}
