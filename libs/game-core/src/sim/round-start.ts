import { ROUND_START_FRONT_GAP, ROUND_START_SQUAD } from '../rules/constants.js';
import type { Character } from './character.js';
import { abovePlanet, type SpawnState, spawnNear } from './spawn.js';
import type { Planet } from './world.js';

/** How far (radians) a squad's spot may turn from straight away from the front line. */
const FACING_JITTER = Math.PI / 3;

/**
 * Ours: spawns every character for a new round. Each team gets one half of the world (a random
 * line through the origin splits it) and starts there in squads of up to {@link ROUND_START_SQUAD}, one
 * squad per planet on the far side of it from the line, among the home planets nearest the
 * line, spread by farthest-point order (and reused, in the same order, when a team has more squads than planets).
 * Respawns during the round keep decla.red's rule (`spawnCharacter`: near a living teammate).
 *
 * Why: decla.red's rule put each team in one crowd at a round start (the first character anywhere,
 * everyone else next to a teammate), so every client's view started with a whole team in it and
 * its bandwidth spiked for the first seconds, well over the bound at 64 and 256 players.
 */
export function spawnRoundStart(sim: SpawnState): void {
  // An empty room draws nothing, so its PRNG (and every later join's spawn) is as before.
  if (sim.characters.length === 0) return;
  for (const ch of sim.characters) ch.alive = false;
  const front = sim.rng.next() * Math.PI * 2;
  for (const team of [0, 1] as const) {
    const members = sim.characters.filter((ch) => ch.team === team);
    if (members.length === 0) continue;
    // The team's side: decla along the front's normal, red against it.
    const sign = team === 0 ? 1 : -1;
    const nx = Math.cos(front) * sign;
    const ny = Math.sin(front) * sign;
    const squads = Math.ceil(members.length / ROUND_START_SQUAD);
    const planets = homePlanets(sim.world.planets, nx, ny, squads * 2);
    const order = spreadOrder(planets, squads, sim.rng.int(planets.length));
    // Members deal out over the squads, so sizes differ by one at most and nobody (of two or more) starts alone.
    for (let s = 0; s < squads; s++) {
      const planet = order[s] as Planet;
      const facing = Math.atan2(ny, nx) + (sim.rng.next() * 2 - 1) * FACING_JITTER;
      const [ax, ay] = abovePlanet(planet, facing);
      for (let i = s; i < members.length; i += squads) spawnNear(sim, members[i] as Character, ax, ay);
    }
  }
}

/**
 * The planets a team starts on: the `count` nearest the front among those at least
 * {@link ROUND_START_FRONT_GAP} inside its half (normal `nx`, `ny`), so squads start spread along
 * the front rather than on the world's rim; with none that deep, any in its half, else all (a world
 * too small to split).
 */
export function homePlanets(
  planets: readonly Planet[],
  nx: number,
  ny: number,
  count: number,
): readonly Planet[] {
  const depth = (p: Planet) => p.x * nx + p.y * ny;
  const deep = planets.filter((p) => depth(p) >= ROUND_START_FRONT_GAP);
  if (deep.length > 0) return deep.sort((a, b) => depth(a) - depth(b)).slice(0, Math.max(1, count));
  const inside = planets.filter((p) => depth(p) > 0);
  return inside.length > 0 ? inside : planets;
}

/**
 * `count` planets from `planets`, each the one farthest from those already picked (starting from
 * `first`); after every planet is picked once the order starts over, so squads wrap evenly.
 */
export function spreadOrder(planets: readonly Planet[], count: number, first: number): Planet[] {
  const out: Planet[] = [];
  const nearest = new Float64Array(planets.length);
  let next = first;
  while (out.length < count) {
    nearest.fill(Number.POSITIVE_INFINITY);
    for (let round = 0; round < planets.length && out.length < count; round++) {
      const picked = planets[next] as Planet;
      out.push(picked);
      nearest[next] = -1;
      let best = -1;
      for (let i = 0; i < planets.length; i++) {
        const p = planets[i] as Planet;
        if (nearest[i] === -1) continue;
        const d = Math.hypot(p.x - picked.x, p.y - picked.y);
        if (d < (nearest[i] as number)) nearest[i] = d;
        if (best === -1 || (nearest[i] as number) > (nearest[best] as number)) best = i;
      }
      if (best === -1) break;
      next = best;
    }
    next = first;
  }
  return out;
}
