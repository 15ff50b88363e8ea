import { GRAVITY_RANGE } from '../src/rules/constants.js';
import { planetSdf } from '../src/sdf/planet.js';
import type { Character } from '../src/sim/character.js';
import type { Simulation } from '../src/sim/simulation.js';
import { StaticIndex } from '../src/sim/spatial.js';
import type { Lamp, Planet, World } from '../src/sim/world.js';

/** The mutable character behind an id (tests reach in to set up scenes). */
export function body(sim: Simulation, id: string): Character {
  const ch = sim.byId.get(id);
  if (ch === undefined) throw new Error(`no character ${id}`);
  return ch;
}

/** The surface point of a planet in direction angle (radians), by bisection along the ray. */
export function surfacePoint(planet: Planet, angle: number): { x: number; y: number } {
  const ux = Math.cos(angle);
  const uy = Math.sin(angle);
  let lo = 0;
  let hi = planet.boundRadius;
  for (let k = 0; k < 50; k++) {
    const mid = (lo + hi) / 2;
    if (planetSdf(planet, planet.x + ux * mid, planet.y + uy * mid) < 0) lo = mid;
    else hi = mid;
  }
  return { x: planet.x + ux * lo, y: planet.y + uy * lo };
}

/** Places a character upright on a planet, feet just above the surface at `angle`. */
export function standOn(ch: Character, planet: Planet, angle: number, lift = 25): void {
  const s = surfacePoint(planet, angle);
  const ux = Math.cos(angle);
  const uy = Math.sin(angle);
  // Frame angle whose local up (−sin, cos) equals (ux, uy).
  ch.placeAt(s.x + ux * lift, s.y + uy * lift, Math.atan2(-ux, uy));
}

/** Places a character in empty space far from every planet (beyond the generated world). */
export function farAway(ch: Character, sim: Simulation, k = 0): void {
  ch.placeAt(sim.world.size * 3 + k * 1000, sim.world.size * 3, 0);
}

/** Plain-data snapshot of everything that evolves, for determinism comparisons. */
export function snapshot(sim: Simulation): string {
  return JSON.stringify({
    tick: sim.tick,
    rng: sim.rng.state,
    scores: sim.scores,
    round: sim.round,
    characters: sim.characters.map((c) => ({
      id: c.id,
      alive: c.alive,
      health: c.health,
      energy: c.energy,
      kills: c.kills,
      deaths: c.deaths,
      angle: c.angle,
      circles: c.circles.map((b) => [b.x, b.y, b.vx, b.vy]),
    })),
    projectiles: sim.projectiles.map((p) => [p.id, p.x, p.y, p.vx, p.vy, p.strength, p.bounces]),
    ownership: sim.world.planets.map((p) => p.ownership),
  });
}

/** A regular n-gon planet without noise (exact, for physics tests). */
export function regularPlanet(id: number, x: number, y: number, radius: number, sides = 7): Planet {
  const vertices: { x: number; y: number }[] = [];
  const xy = new Float64Array(sides * 2);
  for (let i = 0; i < sides; i++) {
    const a = Math.PI / 2 + (i / sides) * Math.PI * 2;
    vertices.push({ x: x + Math.cos(a) * radius, y: y + Math.sin(a) * radius });
    xy[i * 2] = x + Math.cos(a) * radius;
    xy[i * 2 + 1] = y + Math.sin(a) * radius;
  }
  return {
    id,
    x,
    y,
    radius,
    vertices,
    xy,
    noise: { amplitude: 0, frequencies: [3, 7, 13], phases: [0, 0, 0] },
    boundRadius: radius,
    bbox: { minX: x - radius, minY: y - radius, maxX: x + radius, maxY: y + radius },
    ownership: 0.5,
    owner: -1,
  };
}

/** A world made of the given planets and no lamps. */
export function customWorld(planets: Planet[], size = 100000): World {
  return {
    seed: 0,
    size,
    planets,
    lamps: [],
    planetIndex: new StaticIndex(planets, (p) => p.bbox, GRAVITY_RANGE),
    lampIndex: new StaticIndex<Lamp>([], () => ({ minX: 0, minY: 0, maxX: 0, maxY: 0 })),
  };
}
