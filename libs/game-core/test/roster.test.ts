import { describe, expect, test } from 'vitest';
import { TEAM_DECLA, TEAM_RED } from '../src/rules/constants.js';
import { planetSdf } from '../src/sdf/planet.js';
import { smallerTeam, teamCounts } from '../src/sim/roster.js';
import { createSimulation } from '../src/sim/simulation.js';

describe('team balancing', () => {
  test('bots fill to the configured count, split evenly', () => {
    const sim = createSimulation({ seed: 2, botCount: 6 });
    expect(teamCounts(sim, 'bots')).toEqual([3, 3]);
    expect(sim.characters.every((c) => c.alive && c.isBot)).toBe(true);
  });

  test('a joining human takes the smaller team and replaces one of its bots', () => {
    const sim = createSimulation({ seed: 2, botCount: 6 });
    const a = sim.joinHuman('a', 'alice');
    expect(a.team).toBe(TEAM_DECLA);
    expect(teamCounts(sim)).toEqual([3, 3]);
    expect(teamCounts(sim, 'bots')).toEqual([2, 3]);
    const b = sim.joinHuman('b', 'bob');
    expect(b.team).toBe(TEAM_RED); // tie in size → the team with fewer humans
    expect(teamCounts(sim, 'bots')).toEqual([2, 2]);
    sim.joinHuman('c', 'carol');
    expect(teamCounts(sim)).toEqual([3, 3]);
    expect(sim.characters).toHaveLength(6);
  });

  test('more humans than the bot count: no bots, humans still balanced', () => {
    const sim = createSimulation({ seed: 2, botCount: 2 });
    for (let i = 0; i < 5; i++) sim.joinHuman(`h${i}`, `h${i}`);
    expect(teamCounts(sim, 'bots')).toEqual([0, 0]);
    expect(teamCounts(sim, 'humans')).toEqual([3, 2]);
  });

  test('a leaving human is replaced by a bot on the smaller team', () => {
    const sim = createSimulation({ seed: 2, botCount: 4 });
    sim.joinHuman('a', 'alice');
    sim.joinHuman('b', 'bob');
    expect(sim.leaveHuman('a')).toBe(true);
    expect(teamCounts(sim)).toEqual([2, 2]);
    expect(teamCounts(sim, 'bots')).toEqual([2, 1]);
    expect(sim.leaveHuman('nobody')).toBe(false);
  });

  test('spawns find free space: clear of planets and of each other', () => {
    const sim = createSimulation({ seed: 6, botCount: 40 });
    for (const ch of sim.characters) {
      for (const c of ch.circles) {
        for (const p of sim.world.planets) expect(planetSdf(p, c.x, c.y)).toBeGreaterThan(c.r);
      }
      for (const o of sim.characters)
        if (o !== ch) expect(Math.hypot(o.x - ch.x, o.y - ch.y)).toBeGreaterThan(149);
    }
  });

  test('new players without a team go to the smaller team; names are clipped to 20', () => {
    const sim = createSimulation({ seed: 2 });
    sim.addPlayer('x', 'x', TEAM_RED);
    expect(smallerTeam(sim)).toBe(TEAM_DECLA);
    expect(sim.addPlayer('y', 'a very long name indeed, really').team).toBe(TEAM_DECLA);
    expect(sim.character('y')?.name).toHaveLength(20);
    expect(() => sim.addPlayer('y', 'again')).toThrow(/already exists/);
  });
});
