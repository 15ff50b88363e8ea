import { describe, expect, test } from 'vitest';
import { POINTS_PER_PLANET, TEAM_DECLA, TEAM_RED, type Team } from '../src/rules/constants.js';
import type { CharacterView } from '../src/sim/character.js';
import { awardPlanetPoints, type ConquestState } from '../src/sim/conquest.js';
import type { SimEvent } from '../src/sim/events.js';
import { type InterestSource, viewFor } from '../src/sim/interest.js';
import type { ProjectileView } from '../src/sim/projectile.js';
import { fillBots, joinHuman, type RosterState } from '../src/sim/roster.js';
import { StaticIndex } from '../src/sim/spatial.js';
import type { Lamp, Planet } from '../src/sim/world.js';

// The step modules take the few fields they use, so each runs here without a Simulation.

/** A roster of bare characters: only what the roster rules read. */
function fakeRoster(botCount: number): RosterState & { list: CharacterView[] } {
  const list: CharacterView[] = [];
  let bots = 0;
  const roster = {
    list,
    characters: list,
    options: { botCount },
    addPlayer(id: string, name: string, team: Team = TEAM_DECLA, isBot = false) {
      const ch = { id, name, team, isBot, alive: true } as unknown as CharacterView;
      list.push(ch);
      return ch;
    },
    addBot(team?: Team) {
      const counts = [0, 0];
      for (const c of list) counts[c.team] = (counts[c.team] ?? 0) + 1;
      const pick = team ?? ((counts[TEAM_RED] ?? 0) < (counts[TEAM_DECLA] ?? 0) ? TEAM_RED : TEAM_DECLA);
      return roster.addPlayer(`bot-${++bots}`, 'bot', pick, true);
    },
    removePlayer(id: string) {
      const i = list.findIndex((c) => c.id === id);
      if (i >= 0) list.splice(i, 1);
      return i >= 0;
    },
  };
  return roster;
}

describe('step modules on their own structural state', () => {
  test('roster: bots fill up and give way to a human on a plain object', () => {
    const roster = fakeRoster(4);
    fillBots(roster);
    expect(roster.list.map((c) => [c.isBot, c.team])).toEqual([
      [true, TEAM_DECLA],
      [true, TEAM_RED],
      [true, TEAM_DECLA],
      [true, TEAM_RED],
    ]);
    const human = joinHuman(roster, 'h', 'human');
    expect(human.team).toBe(TEAM_DECLA);
    expect(roster.list).toHaveLength(4);
    expect(roster.list.filter((c) => c.isBot)).toHaveLength(3);
  });

  test('conquest: owned planets score and report a point each', () => {
    const events: SimEvent[] = [];
    const planets = [
      { id: 0, owner: TEAM_RED },
      { id: 1, owner: -1 },
      { id: 2, owner: TEAM_RED },
    ] as Planet[];
    const state: ConquestState = {
      world: { planets },
      characters: [],
      scores: [0, 0],
      tick: 9,
      emit: (e) => events.push(e),
    };
    awardPlanetPoints(state);
    expect(state.scores).toEqual([0, 2 * POINTS_PER_PLANET]);
    expect(events.map((e) => e.type === 'point' && e.planetId)).toEqual([0, 2]);
  });

  test('interest: a view of plain characters and projectiles, capped', () => {
    const box = () => ({ minX: 0, minY: 0, maxX: 0, maxY: 0 });
    const ch = (id: string, x: number, team: Team = TEAM_DECLA) =>
      ({ id, x, y: 0, team, alive: true }) as unknown as CharacterView;
    const source: InterestSource = {
      world: {
        planetIndex: new StaticIndex<Planet>([], (p) => p.bbox),
        lampIndex: new StaticIndex<Lamp>([], box),
      },
      characters: [ch('a', 0), ch('b', 300), ch('c', 600, TEAM_RED), ch('far', 9000, TEAM_RED)],
      projectiles: [{ id: 1, x: 10, y: 0, r: 10 } as unknown as ProjectileView],
    };
    const caps = { margin: 1.1, characters: 2, projectiles: 5, directionsPerTeam: 4 };
    const view = viewFor(source, { x: 0, y: 0, width: 2000, height: 2000 }, caps);
    expect(view.characters.map((c) => c.id).sort()).toEqual(['a', 'b']);
    expect(view.projectiles).toHaveLength(1);
    expect(view.offscreen.map((o) => o.id)).toEqual(['far']);
  });
});
