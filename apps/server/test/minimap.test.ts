import { createSimulation, MINIMAP_UNIT, TEAM_DECLA, TEAM_RED } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { minimapFor } from '../src/room/minimap.js';

describe('minimap payload', () => {
  it('lists every planet owner, and to each team only its own living characters', () => {
    const sim = createSimulation({ seed: 12, botCount: 0 });
    sim.addPlayer('d', 'd', TEAM_DECLA);
    sim.addPlayer('r1', 'r1', TEAM_RED);
    sim.addPlayer('r2', 'r2', TEAM_RED);
    const first = sim.world.planets[0];
    if (first) first.owner = TEAM_RED;
    const [decla, red] = minimapFor(sim);
    expect(decla.owners).toHaveLength(sim.world.planets.length);
    expect(decla.owners[0]).toBe(TEAM_RED);
    expect(red.owners).toEqual(decla.owners);
    const d = sim.character('d');
    expect(decla.allies).toEqual([
      Math.round((d?.x ?? 0) / MINIMAP_UNIT),
      Math.round((d?.y ?? 0) / MINIMAP_UNIT),
    ]);
    expect(red.allies).toHaveLength(4);
    (sim.character('r1') as { alive: boolean }).alive = false;
    expect(minimapFor(sim)[1].allies).toHaveLength(2);
  });
});
