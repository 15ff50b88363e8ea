/** The shooter-side pieces of the room cover test: its world, the cover geometry and the drawn target. */
import {
  ANGLE_SCALE,
  type CharacterState,
  CIRCLE_OFFSET_UNIT,
  createPlanetShape,
  GRAVITY_RANGE,
  type Lamp,
  type Planet,
  planetSdf,
  Rng,
  StaticIndex,
  type World,
} from '@decla-red/game-core';

/** A drawn circle: x, y, radius. */
export type Circle = [number, number, number];
/** The cover: a noisy planet of mean radius 100 between the shooter (at 0, 0) and the target's lane. */
export const COVER = { x: 0, y: 300, r: 100 };

/** Open space holding only {@link COVER}. */
export function coverWorld(): World {
  const rng = new Rng(3);
  const planet: Planet = {
    ...createPlanetShape(COVER.x, COVER.y, COVER.r, () => rng.next()),
    id: 0,
    ownership: 0.5,
    owner: -1,
  };
  const none = () => ({ minX: 0, minY: 0, maxX: 0, maxY: 0 });
  return {
    seed: 0,
    size: 100_000,
    planets: [planet],
    lamps: [],
    planetIndex: new StaticIndex([planet], (p) => p.bbox, GRAVITY_RANGE),
    lampIndex: new StaticIndex<Lamp>([], none),
  };
}

/** Every line from `from` to each circle's centre and sides (grown by a projectile's radius) enters the planet. */
export function inCover(world: World, target: readonly Circle[], from: { x: number; y: number }): boolean {
  const planet = world.planets[0] as Planet;
  const blocked = (x: number, y: number) => {
    const n = Math.ceil(Math.hypot(x - from.x, y - from.y) / 6);
    for (let i = 1; i < n; i++) {
      if (planetSdf(planet, from.x + ((x - from.x) * i) / n, from.y + ((y - from.y) * i) / n) < -2)
        return true;
    }
    return false;
  };
  return target.every(([x, y, r]) => {
    const d = Math.hypot(x - from.x, y - from.y);
    const nx = (-(y - from.y) / d) * (r + 20);
    const ny = ((x - from.x) / d) * (r + 20);
    return [-1, 0, 1].every((k) => blocked(x + nx * k, y + ny * k));
  });
}

/** A target snapshot as the shooter's client received it (its arrival stamp and state tick). */
export interface Drawn {
  stamp: number;
  tick: number;
  circles: Circle[];
}

/** The target as drawn at client time `t`: interpolated between the received snapshots. */
export function drawnAt(drawn: readonly Drawn[], t: number): { tick: number; circles: Circle[] } | null {
  if (drawn.length === 0) return null;
  let i = drawn.length - 1;
  while (i > 0 && (drawn[i]?.stamp ?? 0) > t) i--;
  const a = drawn[i] as Drawn;
  const b = drawn[Math.min(i + 1, drawn.length - 1)] as Drawn;
  const f = a === b ? 0 : Math.min(1, Math.max(0, (t - a.stamp) / (b.stamp - a.stamp)));
  const mix = (x: number, y: number) => x + (y - x) * f;
  const circles = a.circles.map(
    (c, k): Circle => [mix(c[0], b.circles[k]?.[0] ?? c[0]), mix(c[1], b.circles[k]?.[1] ?? c[1]), c[2]],
  );
  return { tick: mix(a.tick, b.tick), circles };
}

/** World circles of a decoded character: head, left foot, right foot (schema/entities.ts). */
export function decodedCircles(c: CharacterState): Circle[] {
  const cos = Math.cos(c.angle / ANGLE_SCALE);
  const sin = Math.sin(c.angle / ANGLE_SCALE);
  const at = (lx: number, ly: number, r: number): Circle => {
    const u = CIRCLE_OFFSET_UNIT;
    return [c.x + lx * u * cos - ly * u * sin, c.y + lx * u * sin + ly * u * cos, r];
  };
  return [at(c.c0x, c.c0y, 50), at(c.c1x, c.c1y, 20), at(c.c2x, c.c2y, 20)];
}
