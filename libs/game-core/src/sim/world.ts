import {
  FIRST_PLANET_SIZE,
  GRAVITY_RANGE,
  LAMP_CHANCE,
  LAMP_INTENSITY,
  LAMP_MIN_LAMP_DISTANCE,
  LAMP_MIN_SDF,
  LAMP_RADIUS,
  PLANET_MIN_LAMP_DISTANCE,
  PLANET_MIN_SDF,
  PLANET_SIZE,
  type Team,
  WORLD_RING_SPACING,
  WORLD_SPOT_SPACING,
} from '../rules/constants.js';
import { createPlanetShape, type PlanetShape, planetSdf } from '../sdf/planet.js';
import type { Aabb } from '../sdf/shapes.js';
import { Rng } from './prng.js';
import { StaticIndex } from './spatial.js';

/** A conquerable planet: its static shape plus the conquest state. */
export interface Planet extends PlanetShape {
  /** Index in `world.planets`, stable for the round. */
  readonly id: number;
  /** 0 = fully decla … 1 = fully red; 0.5 neutral. */
  ownership: number;
  /** Owning team, or -1 while neutral (|ownership − 0.5| < 0.1). */
  owner: Team | -1;
}

/** A static coloured circle light. Lamps are drawn and light the scene; they do not collide. */
export interface Lamp {
  readonly id: number;
  readonly x: number;
  readonly y: number;
  readonly radius: number;
  /** CSS hex colour. */
  readonly color: string;
  readonly intensity: number;
}

/** A generated world: planets, lamps and the indexes over them. */
export interface World {
  readonly seed: number;
  readonly size: number;
  readonly planets: readonly Planet[];
  readonly lamps: readonly Lamp[];
  /** Planets by their boxes grown by the gravity range: one query finds gravity and collisions. */
  readonly planetIndex: StaticIndex<Planet>;
  readonly lampIndex: StaticIndex<Lamp>;
}

const lampBox = (l: Lamp): Aabb => ({
  minX: l.x - l.radius,
  minY: l.y - l.radius,
  maxX: l.x + l.radius,
  maxY: l.y + l.radius,
});

function hueColor(rng: Rng): string {
  // A saturated colour from the hue wheel; lamps in decla.red were vivid.
  const h = rng.next() * 6;
  const f = h - Math.floor(h);
  const rgb: [number, number, number][] = [
    [1, f, 0],
    [1 - f, 1, 0],
    [0, 1, f],
    [0, 1 - f, 1],
    [f, 0, 1],
    [1, 0, 1 - f],
  ];
  const c = rgb[Math.floor(h) % 6] as [number, number, number];
  return `#${c
    .map((v) =>
      Math.round(64 + v * 191)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;
}

/**
 * Generates a world as decla.red did: the first planet (size 1600–2400) at the origin, then spots
 * on rings every 500 units out to `size`; each spot is a lamp with 50 % chance (if the planets' SDF
 * there exceeds 200 and no lamp is within 2500) or else a planet of size 300–1600 (if the SDF
 * exceeds 1400 and no lamp is within 1700). Sizes are diameters.
 */
export function generateWorld(seed: number, size: number): World {
  const rng = new Rng(seed);
  const rand = () => rng.next();
  const planets: Planet[] = [];
  const lamps: Lamp[] = [];
  const addPlanet = (x: number, y: number, diameter: number) => {
    const shape = createPlanetShape(x, y, diameter / 2, rand);
    planets.push({ ...shape, id: planets.length, ownership: 0.5, owner: -1 });
  };
  const sdf = (x: number, y: number) => {
    let d = Number.POSITIVE_INFINITY;
    for (const p of planets) d = Math.min(d, planetSdf(p, x, y));
    return d;
  };
  const nearestLamp = (x: number, y: number) => {
    let d = Number.POSITIVE_INFINITY;
    for (const l of lamps) d = Math.min(d, Math.hypot(l.x - x, l.y - y));
    return d;
  };
  addPlanet(0, 0, rng.range(FIRST_PLANET_SIZE[0], FIRST_PLANET_SIZE[1]));
  for (let r = WORLD_RING_SPACING; r <= size; r += WORLD_RING_SPACING) {
    const count = Math.max(1, Math.floor((2 * Math.PI * r) / WORLD_SPOT_SPACING));
    const phase = rng.next() * Math.PI * 2;
    for (let i = 0; i < count; i++) {
      const a = phase + (i / count) * Math.PI * 2;
      const x = Math.cos(a) * r;
      const y = Math.sin(a) * r;
      if (rng.next() < LAMP_CHANCE) {
        if (sdf(x, y) > LAMP_MIN_SDF && nearestLamp(x, y) > LAMP_MIN_LAMP_DISTANCE) {
          const intensity = rng.range(LAMP_INTENSITY[0], LAMP_INTENSITY[1]);
          lamps.push({ id: lamps.length, x, y, radius: LAMP_RADIUS, color: hueColor(rng), intensity });
        }
      } else if (sdf(x, y) > PLANET_MIN_SDF && nearestLamp(x, y) > PLANET_MIN_LAMP_DISTANCE) {
        addPlanet(x, y, rng.range(PLANET_SIZE[0], PLANET_SIZE[1]));
      }
    }
  }
  return {
    seed,
    size,
    planets,
    lamps,
    planetIndex: new StaticIndex(planets, (p) => p.bbox, GRAVITY_RANGE),
    lampIndex: new StaticIndex(lamps, lampBox),
  };
}

/** Signed distance from (x, y) to the nearest of `planets` (count first entries); +∞ if none. */
export function planetsSdf(planets: readonly Planet[], count: number, x: number, y: number): number {
  let d = Number.POSITIVE_INFINITY;
  for (let i = 0; i < count; i++) {
    const v = planetSdf(planets[i] as Planet, x, y);
    if (v < d) d = v;
  }
  return d;
}
