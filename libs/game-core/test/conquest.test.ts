import { describe, expect, test } from 'vitest';
import { CONQUEST_DECAY, CONQUEST_RATE, TEAM_DECLA, TEAM_RED } from '../src/rules/constants.js';
import { ownerOf } from '../src/sim/conquest.js';
import type { SimEvent } from '../src/sim/events.js';
import { createSimulation } from '../src/sim/simulation.js';
import { body, customWorld, farAway, regularPlanet, standOn } from './helpers.js';

function setup(options: { scoreLimit?: number } = {}) {
  const sim = createSimulation({ seed: 8, ...options });
  const planet = regularPlanet(0, 0, 0, 1000, 64);
  const other = regularPlanet(1, 5000, 0, 600, 64);
  sim.setWorld(customWorld([planet, other]));
  return { sim, planet, other };
}

describe('conquest', () => {
  test('ownership moves 0.5/4 per second per character; neutral within 0.1 of 0.5', () => {
    expect(ownerOf(0.55)).toBe(-1);
    expect(ownerOf(0.41)).toBe(-1);
    expect(ownerOf(0.39)).toBe(TEAM_DECLA);
    expect(ownerOf(0.61)).toBe(TEAM_RED);
    const { sim, planet } = setup();
    sim.addPlayer('d', 'd', TEAM_DECLA);
    standOn(body(sim, 'd'), planet, Math.PI / 2);
    sim.advance(1000);
    expect(planet.ownership).toBeCloseTo(0.5 - CONQUEST_RATE, 2);
    sim.addPlayer('d2', 'd2', TEAM_DECLA);
    standOn(body(sim, 'd2'), planet, -Math.PI / 2);
    const before = planet.ownership;
    sim.advance(1000);
    expect(planet.ownership).toBeCloseTo(before - 2 * CONQUEST_RATE, 2);
  });

  test('a planet is captured, scores 1 point per 1.5 s, then decays to neutral when left', () => {
    const { sim, planet } = setup();
    sim.addPlayer('d', 'd', TEAM_DECLA);
    const d = body(sim, 'd');
    standOn(d, planet, Math.PI / 2);
    const events: SimEvent[] = [...sim.advance(4000)];
    expect(events.filter((e) => e.type === 'captured')).toEqual([
      expect.objectContaining({ planetId: 0, team: TEAM_DECLA, previous: -1 }),
    ]);
    expect(planet.ownership).toBeCloseTo(0, 9);
    // The capture is credited to who stood there; falling back to neutral credits nobody.
    expect(sim.character('d')?.captures).toBe(1);
    const pointsAt4s = sim.scores[TEAM_DECLA];
    expect(pointsAt4s).toBeGreaterThanOrEqual(2);
    const pops = sim.advance(3000).filter((e) => e.type === 'point');
    expect(pops).toHaveLength(2);
    expect(pops.every((e) => e.planetId === 0 && e.team === TEAM_DECLA && e.amount === 1)).toBe(true);
    expect(sim.scores[TEAM_DECLA]).toBe(pointsAt4s + 2);
    farAway(d, sim);
    sim.advance(12000);
    expect(planet.ownership).toBeCloseTo(12 * CONQUEST_DECAY, 2);
    const neutral = sim.advance(8000).filter((e) => e.type === 'captured');
    expect(neutral).toEqual([expect.objectContaining({ planetId: 0, team: -1, previous: TEAM_DECLA })]);
    expect(sim.scores[TEAM_RED]).toBe(0);
    expect(sim.character('d')?.captures).toBe(1);
  });

  test('a contested planet does not move', () => {
    const { sim, planet } = setup();
    sim.addPlayer('d', 'd', TEAM_DECLA);
    sim.addPlayer('r', 'r', TEAM_RED);
    standOn(body(sim, 'd'), planet, Math.PI / 2);
    standOn(body(sim, 'r'), planet, -Math.PI / 2);
    sim.advance(3000);
    expect(planet.ownership).toBe(0.5);
  });
});

describe('rounds', () => {
  test('the round ends at the score limit, the end card runs, then a new world starts', () => {
    const { sim, planet } = setup({ scoreLimit: 5 });
    sim.addPlayer('d', 'd', TEAM_DECLA);
    sim.addPlayer('r', 'r', TEAM_RED);
    standOn(body(sim, 'd'), planet, Math.PI / 2);
    farAway(body(sim, 'r'), sim);
    const firstSeed = sim.round.seed;
    const events: SimEvent[] = [];
    for (let i = 0; i < 6000 && sim.round.phase === 'playing'; i++) events.push(...sim.step());
    expect(events.filter((e) => e.type === 'roundEnd')).toEqual([
      expect.objectContaining({ winner: TEAM_DECLA, scores: [5, 0] }),
    ]);
    expect(sim.round).toMatchObject({ phase: 'ended', winner: TEAM_DECLA, number: 1 });
    const frozen = body(sim, 'r').x;
    const during = sim.advance(5900);
    expect(during.some((e) => e.type === 'roundStart')).toBe(false);
    expect(body(sim, 'r').x).toBe(frozen);
    const after = sim.advance(200);
    expect(after.filter((e) => e.type === 'roundStart')).toHaveLength(1);
    expect(after.filter((e) => e.type === 'respawn').map((e) => (e.type === 'respawn' ? e.id : ''))).toEqual([
      'd',
      'r',
    ]);
    expect(sim.round).toMatchObject({ phase: 'playing', winner: -1, number: 2 });
    expect(sim.round.seed).not.toBe(firstSeed);
    expect(sim.scores).toEqual([0, 0]);
    expect(sim.world.planets.length).toBeGreaterThan(10); // a generated world replaced the test one
    // Neutral again; the new round's squads spawn on planets and may have begun to move one (0.2 s).
    expect(sim.world.planets.every((p) => p.owner === -1 && Math.abs(p.ownership - 0.5) < 0.05)).toBe(true);
    expect(sim.characters.every((c) => c.alive && c.kills === 0 && c.deaths === 0)).toBe(true);
  });
});
