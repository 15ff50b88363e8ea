import { describe, expect, test } from 'vitest';
import { inputFrame } from '../src/protocol/messages.js';
import { FOOT_RADIUS, TEAM_DECLA } from '../src/rules/constants.js';
import { planetSdf } from '../src/sdf/planet.js';
import { gravityAt } from '../src/sim/physics.js';
import { createSimulation } from '../src/sim/simulation.js';
import { body, customWorld, farAway, regularPlanet, standOn } from './helpers.js';

function oneCharacter() {
  const sim = createSimulation({ seed: 3 });
  const planet = regularPlanet(0, 0, 0, 1000);
  sim.setWorld(customWorld([planet]));
  sim.addPlayer('c', 'c', TEAM_DECLA);
  return { sim, planet, ch: body(sim, 'c') };
}

describe('gravity', () => {
  test('5000 · ((800 / d)^1.5 − 1) clamped to [0, 50000]', () => {
    const p = regularPlanet(0, 0, 0, 1000);
    const g = { x: 0, y: 0 };
    gravityAt([p], 1400, 0, g);
    expect(g.x).toBeCloseTo(-5000 * (2 ** 1.5 - 1), 6);
    expect(g.y).toBeCloseTo(0, 9);
    gravityAt([p], 0, 1010, g);
    expect(g.y).toBeCloseTo(-50000);
    gravityAt([p], 0, -1900, g);
    expect(g.y).toBe(0);
    gravityAt([p, regularPlanet(1, 3000, 0, 1000)], 1500, 0, g);
    expect(g.x).toBeCloseTo(0, 6);
  });

  test('a character turns to align with gravity', () => {
    const { sim, ch } = oneCharacter();
    ch.placeAt(1500, 0, Math.PI); // right of the planet, upside down; gravity points to −x
    sim.advance(1000);
    // Local up (−sin a, cos a) must point away from the planet: +x, so a ≈ −π/2.
    expect(-Math.sin(ch.angle)).toBeGreaterThan(0.99);
    expect(Math.abs(Math.cos(ch.angle))).toBeLessThan(0.1);
  });
});

describe('walking on planets', () => {
  test('a character lands on a planet and stands without sinking', () => {
    const { sim, planet, ch } = oneCharacter();
    ch.placeAt(0, 1300, 0);
    sim.advance(2000);
    expect(ch.planetId).toBe(0);
    for (let i = 0; i < 8; i++) {
      sim.advance(1000);
      for (const c of ch.circles) expect(planetSdf(planet, c.x, c.y)).toBeGreaterThan(c.r - 1);
      // Feet rest on the ground; the frame sits a little lower as gravity compresses the head spring.
      const feet = planetSdf(planet, ch.x, ch.y);
      expect(feet).toBeGreaterThan(FOOT_RADIUS / 2);
      expect(feet).toBeLessThan(FOOT_RADIUS + 2);
      expect(Math.hypot(ch.vx, ch.vy)).toBeLessThan(1);
    }
    expect(ch.circles[0].y).toBeGreaterThan(ch.circles[1].y + 40); // the head stays up
  });

  test('moving along the surface walks around the planet', () => {
    const { sim, planet, ch } = oneCharacter();
    standOn(ch, planet, Math.PI / 2);
    sim.advance(500);
    const start = Math.atan2(ch.y, ch.x);
    sim.setInput('c', inputFrame({ moveX: 1, moveY: 0, aimX: 1, aimY: 0, shoot: false }));
    sim.advance(1000);
    expect(Math.atan2(ch.y, ch.x)).toBeLessThan(start - 0.2); // moved clockwise (to +x)
    expect(planetSdf(planet, ch.x, ch.y)).toBeLessThan(200); // still near the ground
    for (const c of ch.circles) expect(planetSdf(planet, c.x, c.y)).toBeGreaterThan(c.r - 1);
  });

  test('movement force against drag gives a 600 u/s top speed in empty space', () => {
    const { sim, ch } = oneCharacter();
    farAway(ch, sim);
    sim.setInput('c', inputFrame({ moveX: 3, moveY: 0, aimX: 1, aimY: 0, shoot: false })); // clamped to 1
    sim.advance(1000);
    expect(ch.vx).toBeCloseTo(600, 0);
    expect(ch.vy).toBeCloseTo(0, 6);
  });

  test('a character caught inside a planet is pushed out along the normal', () => {
    const { sim, planet, ch } = oneCharacter();
    ch.placeAt(0, 960, 0); // feet 40 units deep, head partly inside
    sim.step();
    sim.step();
    for (const c of ch.circles) expect(planetSdf(planet, c.x, c.y)).toBeGreaterThan(c.r - 1);
    expect(ch.y).toBeGreaterThan(1000);
  });

  test('a character flying into a planet stops at its surface', () => {
    const { sim, planet, ch } = oneCharacter();
    ch.placeAt(-1700, 0, 0);
    sim.setInput('c', inputFrame({ moveX: 1, moveY: 0, aimX: 1, aimY: 0, shoot: false }));
    for (let i = 0; i < 400; i++) {
      sim.step();
      for (const c of ch.circles) expect(planetSdf(planet, c.x, c.y)).toBeGreaterThan(c.r - 1);
    }
    expect(ch.planetId).toBe(0);
  });
});

describe('characters are solid to each other', () => {
  test('two characters walking into each other stop with their circles apart', () => {
    const sim = createSimulation({ seed: 3 });
    const planet = regularPlanet(0, 0, 0, 1000, 64);
    sim.setWorld(customWorld([planet]));
    sim.addPlayer('a', 'a', TEAM_DECLA);
    sim.addPlayer('b', 'b', TEAM_DECLA);
    const a = body(sim, 'a');
    const b = body(sim, 'b');
    a.placeAt(30000, 30000, 0);
    b.placeAt(30300, 30000, 0);
    sim.setInput('a', inputFrame({ moveX: 1, moveY: 0, aimX: 1, aimY: 0, shoot: false }));
    sim.setInput('b', inputFrame({ moveX: -1, moveY: 0, aimX: 1, aimY: 0, shoot: false }));
    sim.advance(1000);
    for (const ca of a.circles) {
      for (const cb of b.circles)
        expect(Math.hypot(ca.x - cb.x, ca.y - cb.y)).toBeGreaterThan(ca.r + cb.r - 2);
    }
    expect(Math.abs(a.vx - b.vx)).toBeLessThan(50);
    expect(b.x - a.x).toBeGreaterThan(40); // pressed together (springs give), never through
  });
});
