import {
  MAX_ENERGY,
  MAX_HEALTH,
  RESPAWN_SPIRAL_STEP,
  RESPAWN_SPIRAL_TRIES,
  RESPAWN_SPIRAL_TURN,
} from '../rules/constants.js';
import { planetSdf } from '../sdf/planet.js';
import type { Character } from './character.js';
import type { SimEvent } from './events.js';
import { gravityAt } from './physics.js';
import type { Rng } from './prng.js';
import type { Planet, World } from './world.js';

/** What spawning reads (a `Simulation` is one); tests pass their own. */
export interface SpawnState {
  readonly world: Pick<World, 'planets' | 'planetIndex'>;
  readonly characters: readonly Character[];
  readonly rng: Rng;
  readonly tick: number;
  emit(event: SimEvent): void;
}

/** Extra clearance around each circle of a spawning character. */
const SPAWN_CLEARANCE = 10;
/** No other living character's frame within this distance. */
const SPAWN_PERSONAL_SPACE = 150;
const scratch: Planet[] = [];
const g = { x: 0, y: 0 };

function isFree(sim: SpawnState, self: Character, x: number, y: number, angle: number): boolean {
  sim.world.planetIndex.query(x - 200, y - 200, x + 200, y + 200, scratch);
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  for (const b of self.circles) {
    const bx = x + c * b.ox - s * b.oy;
    const by = y + s * b.ox + c * b.oy;
    for (const p of scratch) if (planetSdf(p, bx, by) < b.r + SPAWN_CLEARANCE) return false;
  }
  for (const other of sim.characters) {
    if (other === self || !other.alive) continue;
    if (Math.hypot(other.x - x, other.y - y) < SPAWN_PERSONAL_SPACE) return false;
  }
  return true;
}

function uprightAngle(sim: SpawnState, x: number, y: number): number {
  sim.world.planetIndex.query(x - 200, y - 200, x + 200, y + 200, scratch);
  gravityAt(scratch, x, y, g);
  return g.x === 0 && g.y === 0 ? 0 : Math.atan2(g.x, -g.y);
}

/**
 * Places `ch` alive near a random living teammate (or, with none, just above a random planet),
 * searching outward on an Archimedean spiral for the first spot where all three circles are clear.
 */
export function spawnCharacter(sim: SpawnState, ch: Character): void {
  const mates = sim.characters.filter((o) => o.alive && o.team === ch.team && o !== ch);
  const mate = mates.length > 0 ? mates[sim.rng.int(mates.length)] : undefined;
  if (mate !== undefined) {
    spawnNear(sim, ch, mate.x, mate.y);
    return;
  }
  const planets = sim.world.planets;
  const planet = planets[sim.rng.int(planets.length)] as Planet;
  const a = sim.rng.next() * Math.PI * 2;
  spawnNear(sim, ch, ...abovePlanet(planet, a));
}

/** The spot just above `planet` in direction `angle` where a spawn search starts. */
export function abovePlanet(planet: Planet, angle: number): [number, number] {
  return [
    planet.x + Math.cos(angle) * (planet.boundRadius + 120),
    planet.y + Math.sin(angle) * (planet.boundRadius + 120),
  ];
}

/**
 * Places `ch` alive, full health and energy, at the first free spot on the spiral around
 * (`ax`, `ay`) (at the anchor itself if the spiral finds none), and emits its `respawn`.
 */
export function spawnNear(sim: SpawnState, ch: Character, ax: number, ay: number): void {
  let x = ax;
  let y = ay;
  for (let i = 1; i <= RESPAWN_SPIRAL_TRIES; i++) {
    const a = i * RESPAWN_SPIRAL_TURN;
    const r = 100 + (i * RESPAWN_SPIRAL_STEP * RESPAWN_SPIRAL_TURN) / (Math.PI * 2);
    const cx = ax + Math.cos(a) * r;
    const cy = ay + Math.sin(a) * r;
    if (isFree(sim, ch, cx, cy, uprightAngle(sim, cx, cy))) {
      x = cx;
      y = cy;
      break;
    }
  }
  ch.placeAt(x, y, uprightAngle(sim, x, y));
  ch.alive = true;
  ch.killerId = null;
  ch.health = MAX_HEALTH;
  ch.energy = MAX_ENERGY;
  ch.respawnIn = 0;
  ch.shotCooldown = 0;
  sim.emit({ type: 'respawn', tick: sim.tick, id: ch.id, x, y });
}
