import type { Projectile } from '@decla-red/game-core';

/* What the own-shot predictor (shot-predictor.ts) reads of the server, the character and the private simulation. */

/** Server projectile as the schema carries it (straight flight between refreshes). */
export interface ServerProjectile {
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
}

/** How far the own character is drawn from its simulated body, and how that fades (a `Predictor`). */
export interface DrawnOffset {
  readonly offset: { readonly x: number; readonly y: number };
  fadedLength(length: number, dtMs: number): number;
}

/** What the predictor needs of the private simulation (a `CoreStepper`). */
export interface ShotSource {
  readonly sim: { readonly tick: number; readonly dt: number };
  readonly energy: number;
  newShots(): { projectile: Projectile; tick: number }[];
  nudgeEnergy(delta: number): void;
}
