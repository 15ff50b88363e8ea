import type { Team } from '../rules/constants.js';
import type { Planet } from './world.js';

/** Read-only projectile state. */
export interface ProjectileView {
  readonly id: number;
  readonly ownerId: string;
  readonly team: Team;
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
  readonly r: number;
  /** Remaining strength = damage on hit; fades 20/s. */
  readonly strength: number;
  readonly bounces: number;
}

/** Mutable projectile owned by the simulation. */
export class Projectile implements ProjectileView {
  bounces = 0;
  alive = true;
  /** Ticks into the past its targets are tested at (its shooter's view lag, lag compensation). */
  rewind = 0;
  /** The shooter's client id of this shot (its prediction), or 0. */
  shotId = 0;
  readonly nearby: Planet[] = [];
  queryX = Number.POSITIVE_INFINITY;
  queryY = Number.POSITIVE_INFINITY;

  constructor(
    readonly id: number,
    readonly ownerId: string,
    readonly team: Team,
    public x: number,
    public y: number,
    public vx: number,
    public vy: number,
    readonly r: number,
    public strength: number,
  ) {}
}
