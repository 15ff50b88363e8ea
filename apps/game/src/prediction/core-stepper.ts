import {
  createSimulation,
  generateWorld,
  type InputFrame,
  MAX_ENERGY,
  PHYSICS_HZ,
  type Projectile,
  type Simulation,
  type World,
} from '@decla-red/game-core';
import type { BodyState, Stepper } from './predictor.js';

const SELF = 'self';

/**
 * {@link Stepper} over the game-core simulation: a private simulation holding this round's world
 * (generated from the seed the server publishes, so planets, gravity and collisions are the
 * server's own) and one character, stepped at the server's fixed rate. Shots and energy are
 * predicted too: the character fires in this simulation with game-core's own rules, and its
 * projectiles fly (and bounce) here until the server's copies take over (shot-predictor.ts).
 */
export class CoreStepper implements Stepper {
  readonly sim: Simulation;
  private readonly body: NonNullable<ReturnType<Simulation['byId']['get']>>;
  readonly state: BodyState = { x: 0, y: 0, vx: 0, vy: 0, angle: 0 };
  private fresh: { projectile: Projectile; tick: number }[] = [];

  constructor(worldSeed: number, worldSize: number, team: 0 | 1, stepHz = PHYSICS_HZ) {
    // A score limit nobody reaches keeps the private round from ending.
    this.sim = createSimulation({ seed: 1, worldSize, stepHz, scoreLimit: 1e9, botCount: 0 });
    this.sim.setWorld(CoreStepper.worldFor(worldSeed, worldSize));
    this.sim.addPlayer(SELF, 'self', team, false);
    const body = this.sim.byId.get(SELF);
    if (!body) throw new Error('decla.red: prediction character missing');
    this.body = body;
  }

  /** Seed and size of the world this stepper predicts in. */
  get world(): World {
    return this.sim.world;
  }

  private static cache: World | null = null;

  /** Worlds take a few ms to generate; consecutive steppers of one round share it. */
  static worldFor(seed: number, size: number): World {
    const cached = CoreStepper.cache;
    if (cached && cached.seed === seed && cached.size === size) return cached;
    const world = generateWorld(seed, size);
    CoreStepper.cache = world;
    return world;
  }

  /** The three circles (head, feet) in world units. */
  get circles(): readonly { x: number; y: number; r: number }[] {
    return this.body.circles;
  }

  reset(s: Readonly<BodyState>): void {
    const b = this.body;
    b.alive = true;
    b.placeAt(s.x, s.y, s.angle);
    for (const c of b.circles) {
      c.vx = s.vx;
      c.vy = s.vy;
    }
    b.vx = s.vx;
    b.vy = s.vy;
    this.read();
  }

  nudge(dx: number, dy: number, dvx: number, dvy: number): void {
    const b = this.body;
    for (const c of b.circles) {
      c.x += dx;
      c.y += dy;
      c.vx += dvx;
      c.vy += dvy;
    }
    b.x += dx;
    b.y += dy;
    b.vx += dvx;
    b.vy += dvy;
    this.read();
  }

  advance(input: InputFrame, ms: number): void {
    const b = this.body;
    // The server decides life and death; the private copy always walks.
    b.alive = true;
    // The server's own way in (game-core's applyInput), applied at once rather than queued: the
    // drawn character answers the controls in the same display frame.
    this.sim.setInput(SELF, input);
    for (const e of this.sim.advance(ms)) {
      if (e.type !== 'shot') continue;
      const projectile = this.sim.projectiles.find((p) => p.id === e.projectileId);
      if (projectile) this.fresh.push({ projectile, tick: e.tick });
    }
    this.read();
  }

  /** Aim direction of the predicted character (unit length): the controls' last non-zero aim. */
  get aim(): { readonly x: number; readonly y: number } {
    return { x: this.body.aimX, y: this.body.aimY };
  }

  /** Predicted energy of the character. */
  get energy(): number {
    return this.body.energy;
  }

  /** Shifts the predicted energy (reconciliation with the server's), kept within [0, MAX_ENERGY]. */
  nudgeEnergy(delta: number): void {
    this.body.energy = Math.min(MAX_ENERGY, Math.max(0, this.body.energy + delta));
  }

  /**
   * Projectiles the character fired since the last call, with the step they were fired at (as the
   * server's `shot` event counts it); they fly on in {@link sim}.
   */
  newShots(): { projectile: Projectile; tick: number }[] {
    const out = this.fresh;
    this.fresh = [];
    return out;
  }

  private read(): void {
    const b = this.body;
    this.state.x = b.x;
    this.state.y = b.y;
    this.state.vx = b.vx;
    this.state.vy = b.vy;
    this.state.angle = b.angle;
  }
}
