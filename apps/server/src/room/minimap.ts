import { MINIMAP_UNIT, type MinimapMessage, type Team } from '@decla-red/game-core';

/** What the minimap reads of the simulation (structural, so tests need no room). */
export interface MinimapSource {
  readonly world: { readonly planets: readonly { readonly owner: Team | -1 }[] };
  readonly characters: readonly {
    readonly team: Team;
    readonly alive: boolean;
    readonly x: number;
    readonly y: number;
  }[];
}

/**
 * One minimap payload per team: planet owners for everyone, positions of that team's living
 * characters only (the enemy stays hidden beyond your view). Built once per team, sent to each
 * of its clients.
 */
export function minimapFor(sim: MinimapSource, unit = MINIMAP_UNIT): [MinimapMessage, MinimapMessage] {
  const owners = sim.world.planets.map((p) => p.owner);
  const allies: [number[], number[]] = [[], []];
  for (const c of sim.characters) {
    if (!c.alive) continue;
    allies[c.team].push(Math.round(c.x / unit), Math.round(c.y / unit));
  }
  return [
    { owners, allies: allies[0] },
    { owners, allies: allies[1] },
  ];
}
