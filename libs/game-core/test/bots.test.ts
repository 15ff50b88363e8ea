import { describe, expect, test } from 'vitest';
import { TEAM_DECLA, TEAM_RED } from '../src/rules/constants.js';
import { BOT_NAMES } from '../src/sim/bots.js';
import type { SimEvent } from '../src/sim/events.js';
import { createSimulation } from '../src/sim/simulation.js';
import { body, customWorld, regularPlanet } from './helpers.js';

function world(size = 100000) {
  const sim = createSimulation({ seed: 21 });
  const planet = regularPlanet(0, 0, 0, 1000, 64);
  sim.setWorld(customWorld([planet], size));
  return { sim, planet };
}

const dist = (a: { x: number; y: number }, b: { x: number; y: number }) => Math.hypot(a.x - b.x, a.y - b.y);

describe('bots', () => {
  test('are named after a preset, with no marker in the name (clients draw it from isBot)', () => {
    const { sim } = world();
    const bot = sim.addBot(TEAM_RED);
    expect(BOT_NAMES).toContain(bot.name);
    expect(bot.name).toMatch(/^[A-Za-z]+$/);
    expect(bot.isBot).toBe(true);
  });

  test('go to the nearest planet not owned by their team and conquer it', () => {
    const { sim, planet } = world();
    const bot = body(sim, sim.addBot(TEAM_RED).id);
    bot.placeAt(3500, 0, 0);
    const events: SimEvent[] = [];
    for (let i = 0; i < 20; i++) events.push(...sim.advance(1000));
    expect(bot.bot?.mode).toBe('wander'); // the only planet is now red: nothing left to conquer
    expect(planet.owner).toBe(TEAM_RED);
    expect(events.some((e) => e.type === 'captured' && e.team === TEAM_RED)).toBe(true);
  });

  test('shoot at an enemy within 1000 with jittered aim, about every second', () => {
    const { sim } = world();
    const bot = body(sim, sim.addBot(TEAM_DECLA).id);
    sim.addPlayer('enemy', 'enemy', TEAM_RED);
    const enemy = body(sim, 'enemy');
    bot.placeAt(0, 20000, 0);
    enemy.placeAt(700, 20000, 0);
    const shots: SimEvent[] = [];
    for (let i = 0; i < 8; i++) shots.push(...sim.advance(1000).filter((e) => e.type === 'shot'));
    expect(shots.length).toBeGreaterThanOrEqual(3);
    expect(shots.length).toBeLessThanOrEqual(16);
    for (const s of sim.projectiles) {
      const ux = s.vx / Math.hypot(s.vx, s.vy);
      expect(ux).toBeGreaterThan(0.5); // roughly toward the enemy on the +x side
    }
  });

  test('flee from an enemy within 500 and from anyone within 200', () => {
    const { sim } = world();
    const bot = body(sim, sim.addBot(TEAM_DECLA).id);
    sim.addPlayer('enemy', 'enemy', TEAM_RED);
    sim.addPlayer('mate', 'mate', TEAM_DECLA);
    bot.placeAt(0, 20000, 0);
    body(sim, 'enemy').placeAt(400, 20000, 0);
    body(sim, 'mate').placeAt(0, 40000, 0);
    sim.advance(1000);
    expect(bot.bot?.mode).toBe('flee');
    // Moving away from the enemy (the next decision may chase again: the table makes bots kite).
    const enemy = body(sim, 'enemy');
    const away = ((bot.x - enemy.x) * bot.vx + (bot.y - enemy.y) * bot.vy) / dist(bot, enemy);
    expect(away).toBeGreaterThan(500);

    body(sim, 'enemy').placeAt(0, -30000, 0);
    // Just before the next decision, a teammate appears 150 away.
    while ((bot.bot?.decideIn ?? 0) > sim.dt * 1.5) sim.step();
    body(sim, 'mate').placeAt(bot.x + 150, bot.y, 0);
    sim.step();
    sim.step();
    expect(bot.bot?.mode).toBe('flee');
    expect(bot.bot?.goalX).toBeLessThan(bot.x - 500);
  });

  test('chase the nearest enemy between 1000 and 2000 away', () => {
    const { sim } = world();
    const bot = body(sim, sim.addBot(TEAM_DECLA).id);
    sim.addPlayer('enemy', 'enemy', TEAM_RED);
    bot.placeAt(0, 20000, 0);
    body(sim, 'enemy').placeAt(1600, 20000, 0);
    sim.advance(1000);
    expect(bot.bot?.mode).toBe('chase');
    expect(bot.bot?.targetId).toBe('enemy');
    const before = dist(bot, body(sim, 'enemy'));
    sim.advance(500);
    expect(dist(bot, body(sim, 'enemy'))).toBeLessThan(before - 150);
  });

  test('head home when beyond the world radius', () => {
    const { sim } = world(2000);
    const bot = body(sim, sim.addBot(TEAM_DECLA).id);
    bot.placeAt(6000, 0, 0);
    sim.advance(1000);
    expect(bot.bot?.mode).toBe('home');
    const before = Math.hypot(bot.x, bot.y);
    sim.advance(1000);
    expect(Math.hypot(bot.x, bot.y)).toBeLessThan(before - 300);
  });
});
