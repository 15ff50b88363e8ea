import { inputFrame } from '../protocol/messages.js';
import { TEAM_DECLA, TEAM_RED } from '../rules/constants.js';
import { Projectile } from './projectile.js';
import { createSimulation, type Simulation } from './simulation.js';

/** Parameters of {@link buildBenchScenario}. */
export interface BenchOptions {
  /** Humans, given deterministic wandering inputs that keep shooting. */
  players: number;
  bots: number;
  /** Projectiles kept in flight (topped up before every step). */
  projectiles: number;
  /** @defaultValue 1 */
  seed?: number;
  /** @defaultValue 8000 */
  worldSize?: number;
}

/** A ready scenario: call `step()` in a timing loop. */
export interface BenchScenario {
  readonly sim: Simulation;
  /** Tops projectiles up to the requested count, refreshes inputs every 0.5 s, runs one step. */
  step(): void;
}

/**
 * Builds the physics benchmark scenario (default world, humans with changing inputs, bots, a
 * steady projectile count). The server's `bench:server` times `step()`.
 */
export function benchStep(players: number, bots: number, projectiles: number, seed = 1): BenchScenario {
  return buildBenchScenario({ players, bots, projectiles, seed });
}

/** Same as {@link benchStep} with an options object. */
export function buildBenchScenario(options: BenchOptions): BenchScenario {
  const sim = createSimulation({
    seed: options.seed ?? 1,
    worldSize: options.worldSize ?? 8000,
    botCount: options.bots,
    scoreLimit: Number.POSITIVE_INFINITY,
  });
  const humans: string[] = [];
  for (let i = 0; i < options.players; i++) {
    const id = `player-${i}`;
    sim.addPlayer(id, `player ${i}`, i % 2 === 0 ? TEAM_DECLA : TEAM_RED, false);
    humans.push(id);
  }
  const steer = () => {
    for (const id of humans) {
      const a = sim.rng.next() * Math.PI * 2;
      const b = sim.rng.next() * Math.PI * 2;
      sim.setInput(
        id,
        inputFrame({
          moveX: Math.cos(a),
          moveY: Math.sin(a),
          aimX: Math.cos(b),
          aimY: Math.sin(b),
          shoot: true,
        }),
      );
    }
  };
  steer();
  const step = () => {
    if (sim.tick % 100 === 0) steer();
    const chars = sim.characters;
    while (sim.projectiles.length < options.projectiles && chars.length > 0) {
      const owner = chars[sim.rng.int(chars.length)];
      if (owner === undefined) break;
      const a = sim.rng.next() * Math.PI * 2;
      sim.projectiles.push(
        new Projectile(
          sim.nextProjectileId++,
          owner.id,
          owner.team,
          owner.x,
          owner.y + 200,
          Math.cos(a) * 2500,
          Math.sin(a) * 2500,
          20,
          40,
        ),
      );
    }
    sim.step();
  };
  return { sim, step };
}
