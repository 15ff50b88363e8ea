import type { Schema } from '@colyseus/schema';
import type { GameState, InterestView } from '@decla-red/game-core';

/**
 * The schema entities one client should see: what the simulation's `viewFor` found near its view,
 * plus its own character (alive or not) and its private `self` entry.
 */
export function visibleEntities(state: GameState, seen: InterestView, selfId: string): Set<Schema> {
  const { characters, projectiles, planets, lamps } = state;
  const next = new Set<Schema>();
  const add = (entry: Schema | undefined) => {
    if (entry) next.add(entry);
  };
  add(characters.get(selfId));
  add(state.self.get(selfId));
  for (const c of seen.characters) add(characters.get(c.id));
  for (const p of seen.projectiles) add(projectiles.get(String(p.id)));
  for (const p of seen.planets) add(planets.get(String(p.id)));
  for (const l of seen.lamps) add(lamps.get(String(l.id)));
  return next;
}
