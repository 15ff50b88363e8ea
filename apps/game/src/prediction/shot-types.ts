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

/** A predicted own shot the ShotPredictor tracks (internal). */
export interface OwnShot {
  readonly id: number;
  readonly projectile: Projectile;
  readonly firedAt: number;
  /** Private-simulation tick it was fired at (its age is counted from there). */
  readonly localTick: number;
  team: number;
  /** The server's projectile id and fire tick, once matched. */
  serverId: string | null;
  serverTick: number;
  /** Its echo time has been taken into the refusal deadline. */
  echoed: boolean;
  lastX: number;
  lastY: number;
  /** The drawn character's offset at the muzzle, fading as the character's does. */
  carryX: number;
  carryY: number;
  /** Corrections onto the server's path, fading over {@link SMOOTHING_MS}. */
  offsetX: number;
  offsetY: number;
}
