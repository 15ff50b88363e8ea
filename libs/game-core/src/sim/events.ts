import type { Team } from '../rules/constants.js';

/** A projectile was fired. */
export interface ShotEvent {
  readonly type: 'shot';
  readonly tick: number;
  readonly shooterId: string;
  readonly projectileId: number;
  readonly x: number;
  readonly y: number;
  readonly strength: number;
  /** The shooter's client id of the shot, when it predicted it (see `InputFrame.shot`). */
  readonly shotId?: number;
}

/** A projectile hit an enemy; `damage` is the projectile's remaining strength. */
export interface HitEvent {
  readonly type: 'hit';
  readonly tick: number;
  readonly projectileId: number;
  readonly shooterId: string;
  readonly targetId: string;
  readonly damage: number;
  readonly x: number;
  readonly y: number;
}

/** A character died; the killer's team scored 10. */
export interface KillEvent {
  readonly type: 'kill';
  readonly tick: number;
  readonly killerId: string;
  readonly victimId: string;
  readonly team: Team;
}

/** A character (re)appeared in the world. */
export interface RespawnEvent {
  readonly type: 'respawn';
  readonly tick: number;
  readonly id: string;
  readonly x: number;
  readonly y: number;
}

/** A planet's owner changed (`team` -1 = became neutral). */
export interface CapturedEvent {
  readonly type: 'captured';
  readonly tick: number;
  readonly planetId: number;
  readonly team: Team | -1;
  readonly previous: Team | -1;
}

/** An owned planet gave its team points (the "+1" pop-up). */
export interface PointEvent {
  readonly type: 'point';
  readonly tick: number;
  readonly planetId: number;
  readonly team: Team;
  readonly amount: number;
}

/** A team reached the score limit; the end card runs for `endCardSeconds`. */
export interface RoundEndEvent {
  readonly type: 'roundEnd';
  readonly tick: number;
  readonly winner: Team;
  readonly scores: readonly [number, number];
}

/** A new world was generated and everyone respawned. */
export interface RoundStartEvent {
  readonly type: 'roundStart';
  readonly tick: number;
  readonly round: number;
  readonly seed: number;
}

/** Everything the simulation reports to the server for broadcasting. */
export type SimEvent =
  | ShotEvent
  | HitEvent
  | KillEvent
  | RespawnEvent
  | CapturedEvent
  | PointEvent
  | RoundEndEvent
  | RoundStartEvent;
