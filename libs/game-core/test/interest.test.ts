import { describe, expect, test } from 'vitest';
import {
  FAIR_VIEW_AREA,
  TEAM_DECLA,
  TEAM_RED,
  VIEW_MAX_CHARACTERS,
  VIEW_MAX_DIRECTIONS_PER_TEAM,
  VIEW_MAX_PROJECTILES,
} from '../src/rules/constants.js';
import { clampViewArea, fairViewSize } from '../src/sim/interest.js';
import { Projectile } from '../src/sim/projectile.js';
import { createSimulation } from '../src/sim/simulation.js';
import { body, customWorld, regularPlanet } from './helpers.js';

describe('fair view', () => {
  test('every aspect ratio sees 1920×1080×4 units², extreme aspects clamped to 3:1', () => {
    for (const aspect of [16 / 9, 1, 9 / 16, 2.5]) {
      const v = fairViewSize(aspect);
      expect(v.width * v.height).toBeCloseTo(FAIR_VIEW_AREA, 3);
      expect(v.width / v.height).toBeCloseTo(aspect, 9);
    }
    expect(fairViewSize(16 / 9)).toEqual({ width: 3840, height: 2160 });
    const wide = fairViewSize(20);
    expect(wide.width / wide.height).toBeCloseTo(3, 9);
  });

  test('a client-provided view is bounded by the fair view', () => {
    const big = clampViewArea({ x: 10, y: 20, width: 16000, height: 9000 });
    expect(big).toEqual({ x: 10, y: 20, width: 3840, height: 2160 });
    expect(clampViewArea({ x: 0, y: 0, width: 1000, height: 500 })).toEqual({
      x: 0,
      y: 0,
      width: 1000,
      height: 500,
    });
    const strip = clampViewArea({ x: 0, y: 0, width: 100000, height: 10 });
    expect(strip.width * strip.height).toBeLessThanOrEqual(FAIR_VIEW_AREA);
    expect(clampViewArea({ x: 0, y: 0, width: Number.NaN, height: -5 })).toMatchObject({
      width: 0,
      height: 0,
    });
  });
});

describe('interest management', () => {
  test('entities inside the view × VIEW_MARGIN (1.1) are sent; living characters outside get directions', () => {
    const sim = createSimulation({ seed: 4 });
    const planets = [
      regularPlanet(0, 0, 0, 500, 16),
      regularPlanet(1, 3150, 0, 500, 16), // box from x = 2650: far outside
      regularPlanet(2, 2800, 5000, 500, 16),
      // Box from x = 1400: outside a 2000-wide view (margin edge 1100), inside a 3000-wide one (1650).
      regularPlanet(3, 1900, 0, 500, 16),
    ];
    sim.setWorld(customWorld(planets));
    sim.addPlayer('near', 'near', TEAM_DECLA);
    sim.addPlayer('far', 'far', TEAM_RED);
    sim.addPlayer('dead', 'dead', TEAM_RED);
    body(sim, 'near').placeAt(1050, 0, 0); // beyond the rect (±1000), inside the margin (±1100)
    body(sim, 'far').placeAt(0, -5000, 0);
    body(sim, 'dead').placeAt(8000, 0, 0);
    body(sim, 'dead').alive = false;
    sim.projectiles.push(new Projectile(1, 'near', TEAM_DECLA, -1080, 0, 0, 0, 20, 10));
    sim.projectiles.push(new Projectile(2, 'near', TEAM_DECLA, -1200, 0, 0, 0, 20, 10));
    const view = sim.viewFor({ x: 0, y: 0, width: 2000, height: 2000 });
    expect(view.planets.map((p) => p.id)).toEqual([0]);
    expect(view.characters.map((c) => c.id)).toEqual(['near']);
    expect(view.projectiles.map((p) => p.id)).toEqual([1]);
    expect(view.offscreen).toHaveLength(1);
    const arrow = view.offscreen[0];
    expect(arrow).toMatchObject({ id: 'far', team: TEAM_RED });
    expect(arrow?.dx).toBeCloseTo(0, 2);
    expect(arrow?.dy).toBeCloseTo(-1, 2);
    const wide = sim.viewFor({ x: 0, y: 0, width: 3000, height: 2000 });
    expect(wide.planets.map((p) => p.id)).toEqual([0, 3]);
  });

  test('a crowd is capped to the nearest characters, projectiles and arrows (bounded bandwidth)', () => {
    const sim = createSimulation({ seed: 4 });
    sim.setWorld(customWorld([regularPlanet(0, 50000, 0, 500, 16)]));
    // 100 characters in view on a line out from the centre, 100 far off-screen per team.
    for (let i = 0; i < 100; i++) {
      sim.addPlayer(`in${i}`, `in${i}`, i % 2 === 0 ? TEAM_DECLA : TEAM_RED);
      body(sim, `in${i}`).placeAt(10 * i, 0, 0);
      sim.projectiles.push(new Projectile(i, `in${i}`, TEAM_DECLA, -5 * i, 0, 0, 0, 20, 10));
      sim.projectiles.push(new Projectile(1000 + i, `in${i}`, TEAM_DECLA, 0, -5 * i, 0, 0, 20, 10));
    }
    for (let i = 0; i < 100; i++) {
      sim.addPlayer(`out${i}`, `out${i}`, i % 2 === 0 ? TEAM_DECLA : TEAM_RED);
      body(sim, `out${i}`).placeAt(20000 + 100 * i, 0, 0);
    }
    const view = sim.viewFor({ x: 0, y: 0, width: 3840, height: 2160 });
    expect(view.characters).toHaveLength(VIEW_MAX_CHARACTERS);
    expect(view.characters.map((c) => c.id)).toEqual(
      Array.from({ length: VIEW_MAX_CHARACTERS }, (_, i) => `in${i}`),
    );
    expect(view.projectiles).toHaveLength(VIEW_MAX_PROJECTILES);
    expect(Math.max(...view.projectiles.map((p) => Math.hypot(p.x, p.y)))).toBeLessThanOrEqual(
      (5 * VIEW_MAX_PROJECTILES) / 2,
    );
    const perTeam = (team: number) => view.offscreen.filter((o) => o.team === team);
    expect(perTeam(TEAM_DECLA)).toHaveLength(VIEW_MAX_DIRECTIONS_PER_TEAM);
    expect(perTeam(TEAM_RED)).toHaveLength(VIEW_MAX_DIRECTIONS_PER_TEAM);
    // The nearest ones are kept.
    expect(perTeam(TEAM_DECLA)[0]?.id).toBe('out0');
    expect(Math.max(...view.offscreen.map((o) => o.distance))).toBeLessThan(
      20000 + 100 * 2 * VIEW_MAX_DIRECTIONS_PER_TEAM,
    );
  });

  test('generated lamps and planets are found through the indexes', () => {
    const sim = createSimulation({ seed: 9 });
    const view = sim.viewFor({ x: 0, y: 0, width: 40000, height: 40000 });
    expect(view.planets).toHaveLength(sim.world.planets.length);
    expect(view.lamps).toHaveLength(sim.world.lamps.length);
    const small = sim.viewFor({ x: 0, y: 0, width: 100, height: 100 });
    expect(small.planets.map((p) => p.id)).toEqual([0]);
  });
});
