import { TEAM_DECLA, TEAM_RED, type Team } from '../rules/constants.js';
import type { CharacterView } from './character.js';

/** What the roster rules read and change (a `Simulation` is one); tests pass their own. */
export interface RosterState {
  readonly characters: readonly CharacterView[];
  readonly options: { readonly botCount: number };
  addPlayer(id: string, name: string, team?: Team, isBot?: boolean): CharacterView;
  addBot(team?: Team): CharacterView;
  removePlayer(id: string): boolean;
}

/** Characters per team, optionally only bots or only humans. */
export function teamCounts(sim: RosterState, filter?: 'bots' | 'humans'): [number, number] {
  const counts: [number, number] = [0, 0];
  for (const ch of sim.characters) {
    if (filter === 'bots' && !ch.isBot) continue;
    if (filter === 'humans' && ch.isBot) continue;
    counts[ch.team]++;
  }
  return counts;
}

/** The team with fewer characters; ties go to the team with fewer humans, then to decla. */
export function smallerTeam(sim: RosterState): Team {
  const all = teamCounts(sim);
  if (all[TEAM_DECLA] !== all[TEAM_RED]) return all[TEAM_DECLA] < all[TEAM_RED] ? TEAM_DECLA : TEAM_RED;
  const humans = teamCounts(sim, 'humans');
  return humans[TEAM_RED] < humans[TEAM_DECLA] ? TEAM_RED : TEAM_DECLA;
}

function lastBotOf(sim: RosterState, team: Team | -1): string | undefined {
  for (let i = sim.characters.length - 1; i >= 0; i--) {
    const ch = sim.characters[i];
    if (ch?.isBot && (team === -1 || ch.team === team)) return ch.id;
  }
  return undefined;
}

/**
 * Keeps max(0, botCount − humans) bots: surplus bots leave from the larger team, missing ones join
 * the smaller team, so the teams stay balanced.
 */
export function fillBots(sim: RosterState): void {
  const humans = sim.characters.filter((c) => !c.isBot).length;
  const target = Math.max(0, sim.options.botCount - humans);
  let bots = sim.characters.length - humans;
  while (bots > target) {
    const all = teamCounts(sim);
    const larger: Team = all[TEAM_RED] > all[TEAM_DECLA] ? TEAM_RED : TEAM_DECLA;
    const id = lastBotOf(sim, larger) ?? lastBotOf(sim, -1);
    if (id === undefined) break;
    sim.removePlayer(id);
    bots--;
  }
  while (bots < target) {
    sim.addBot();
    bots++;
  }
}

/** A human joins the smaller team and replaces one of that team's bots. */
export function joinHuman(sim: RosterState, id: string, name: string): CharacterView {
  const team = smallerTeam(sim);
  const bot = lastBotOf(sim, team);
  if (bot !== undefined) sim.removePlayer(bot);
  const view = sim.addPlayer(id, name, team, false);
  fillBots(sim);
  return view;
}

/** A human leaves; bots refill. */
export function leaveHuman(sim: RosterState, id: string): boolean {
  const removed = sim.removePlayer(id);
  fillBots(sim);
  return removed;
}
