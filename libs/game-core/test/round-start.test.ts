import { describe, expect, test } from 'vitest';
import {
  FAIR_VIEW_AREA,
  ROUND_START_FRONT_GAP,
  ROUND_START_SQUAD,
  TEAM_DECLA,
  TEAM_RED,
  VIEW_MARGIN,
} from '../src/rules/constants.js';
import { homePlanets, spreadOrder } from '../src/sim/round-start.js';
import { createSimulation, type Simulation } from '../src/sim/simulation.js';
import { generateWorld } from '../src/sim/world.js';

// The fair 16:9 view with the interest margin: what one client receives characters from.
const VIEW_H = Math.sqrt(FAIR_VIEW_AREA / (16 / 9)) * VIEW_MARGIN;
const VIEW_W = VIEW_H * (16 / 9);
const inView = (a: { x: number; y: number }, b: { x: number; y: number }) =>
  Math.abs(a.x - b.x) < VIEW_W / 2 && Math.abs(a.y - b.y) < VIEW_H / 2;
/** The server's default world radius for a room of `n` (apps/server worldSizeFor: 8000 per 32, by √). */
const worldFor = (n: number) => Math.round(8000 * Math.sqrt(Math.max(32, n) / 32));
/** Most team mates (counting itself) and enemies any character has in its view. */
function crowding(sim: Simulation): { mates: number; enemies: number } {
  let mates = 0;
  let enemies = 0;
  for (const c of sim.characters) {
    const seen = sim.characters.filter((o) => inView(c, o));
    mates = Math.max(mates, seen.filter((o) => o.team === c.team).length);
    enemies = Math.max(enemies, seen.filter((o) => o.team !== c.team).length);
  }
  return { mates, enemies };
}

// decla.red's rule put a whole team into one view (8, 32 or 128 mates); at most two squads share one now.
const MAX_MATES_IN_VIEW = 2 * ROUND_START_SQUAD;

describe('round-start spawns (ours: squads spread over each team half)', () => {
  for (const players of [16, 64, 256]) {
    test(`${players} players: ≤ ${MAX_MATES_IN_VIEW} team mates and no enemy in any view at the first tick`, () => {
      for (const seed of [1, 2, 3]) {
        const sim = createSimulation({ seed, botCount: players, worldSize: worldFor(players) });
        expect(sim.characters.every((c) => c.alive)).toBe(true);
        expect(crowding(sim)).toMatchObject({ enemies: 0 });
        expect(crowding(sim).mates).toBeLessThanOrEqual(MAX_MATES_IN_VIEW);
      }
    });
  }

  test('a squad spawns together: every character has a team mate within 600 units', () => {
    const sim = createSimulation({ seed: 4, botCount: 64, worldSize: worldFor(64) });
    for (const c of sim.characters) {
      const mate = sim.characters.some(
        (o) => o !== c && o.team === c.team && Math.hypot(o.x - c.x, o.y - c.y) < 600,
      );
      expect(mate).toBe(true);
    }
  });

  test('the teams start on opposite sides: their centroids lie far apart', () => {
    const sim = createSimulation({ seed: 5, botCount: 64, worldSize: worldFor(64) });
    const centroid = (team: number) => {
      const members = sim.characters.filter((c) => c.team === team);
      const x = members.reduce((a, c) => a + c.x, 0) / members.length;
      const y = members.reduce((a, c) => a + c.y, 0) / members.length;
      return { x, y };
    };
    const d = centroid(TEAM_DECLA);
    const r = centroid(TEAM_RED);
    expect(Math.hypot(d.x - r.x, d.y - r.y)).toBeGreaterThan(2 * ROUND_START_FRONT_GAP);
  });

  test('every new round spreads again, not only the first', () => {
    const sim = createSimulation({
      seed: 7,
      botCount: 64,
      worldSize: worldFor(64),
      scoreLimit: 1,
      endCardSeconds: 0.1,
    });
    let started = false;
    for (let i = 0; i < 200 * 30 && !started; i++) started = sim.step().some((e) => e.type === 'roundStart');
    expect(started).toBe(true);
    expect(sim.round.number).toBe(2);
    expect(crowding(sim)).toMatchObject({ enemies: 0 });
    expect(crowding(sim).mates).toBeLessThanOrEqual(MAX_MATES_IN_VIEW);
  });
});

describe('home planets and their spread order', () => {
  const world = generateWorld(3, 11_314);

  test('home planets lie deep in the team half, nearest the front first; halves do not overlap', () => {
    const decla = homePlanets(world.planets, 1, 0, 10);
    const red = homePlanets(world.planets, -1, 0, 10);
    expect(decla).toHaveLength(10);
    for (const p of decla) expect(p.x).toBeGreaterThanOrEqual(ROUND_START_FRONT_GAP);
    for (const p of red) expect(p.x).toBeLessThanOrEqual(-ROUND_START_FRONT_GAP);
    const depths = decla.map((p) => p.x);
    expect(depths).toEqual([...depths].sort((a, b) => a - b));
  });

  test('a world too small to split still has somewhere to start', () => {
    const tiny = generateWorld(1, 400);
    expect(homePlanets(tiny.planets, 1, 0, 4).length).toBeGreaterThan(0);
    const sim = createSimulation({ seed: 1, botCount: 6, worldSize: 400 });
    expect(sim.characters.every((c) => c.alive && Number.isFinite(c.x) && Number.isFinite(c.y))).toBe(true);
  });

  test('farthest-point order: each pick is the farthest from the earlier ones; more squads than planets wrap', () => {
    const planets = homePlanets(world.planets, 0, 1, 8);
    const order = spreadOrder(planets, planets.length, 0);
    expect(new Set(order).size).toBe(planets.length);
    for (let k = 1; k < order.length; k++) {
      const gap = (p: (typeof order)[number]) =>
        Math.min(...order.slice(0, k).map((q) => Math.hypot(p.x - q.x, p.y - q.y)));
      const chosen = gap(order[k] as (typeof order)[number]);
      for (const rest of order.slice(k)) expect(chosen).toBeGreaterThanOrEqual(gap(rest));
    }
    expect(spreadOrder(planets, planets.length * 2 + 1, 0)).toEqual([...order, ...order, order[0]]);
  });
});
