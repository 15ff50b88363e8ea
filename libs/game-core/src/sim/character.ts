import {
  FOOT_OFFSET_X,
  FOOT_RADIUS,
  FOOT_SPRING,
  HEAD_OFFSET_Y,
  HEAD_RADIUS,
  HEAD_SPRING,
  MAX_ENERGY,
  MAX_HEALTH,
  NAME_MAX_LENGTH,
  type Team,
} from '../rules/constants.js';
import type { BotBrain } from './brain.js';
import { InputStream } from './input-stream.js';
import type { RewindWindow } from './rewind-window.js';
import type { Planet } from './world.js';

/** One of a character's three circles, a point mass on a spring. */
export class CircleBody {
  x = 0;
  y = 0;
  vx = 0;
  vy = 0;
  constructor(
    /** Radius. */
    readonly r: number,
    /** Rest position in the character frame (y = up). */
    readonly ox: number,
    readonly oy: number,
    /** Spring constant toward the rest position. */
    readonly k: number,
  ) {}
}

/** Read-only circle as seen from outside the simulation. */
export interface CircleView {
  readonly x: number;
  readonly y: number;
  readonly r: number;
}

/** Read-only character state. */
export interface CharacterView {
  readonly id: string;
  readonly name: string;
  readonly team: Team;
  readonly isBot: boolean;
  readonly alive: boolean;
  readonly health: number;
  readonly energy: number;
  readonly kills: number;
  readonly deaths: number;
  /** Planets this character helped capture: standing on one when its team took it. */
  readonly captures: number;
  /** Frame origin (between the feet) and its mean velocity. */
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
  /** Rotation of the frame: local up (0, 1) maps to (−sin angle, cos angle). */
  readonly angle: number;
  /** Head, left foot, right foot. */
  readonly circles: readonly [CircleView, CircleView, CircleView];
  /** Seconds until respawn while dead, else 0. */
  readonly respawnIn: number;
  /** Id of the planet the character stands on, or -1. */
  readonly planetId: number;
  /** While dead: who killed it (the camera and the server's interest follow them), else null. */
  readonly killerId: string | null;
}

/** Mutable character state owned by the simulation. */
export class Character implements CharacterView {
  alive = false;
  health = MAX_HEALTH;
  energy = MAX_ENERGY;
  kills = 0;
  deaths = 0;
  captures = 0;
  x = 0;
  y = 0;
  vx = 0;
  vy = 0;
  angle = 0;
  respawnIn = 0;
  planetId = -1;
  killerId: string | null = null;
  readonly circles: [CircleBody, CircleBody, CircleBody] = [
    new CircleBody(HEAD_RADIUS, 0, HEAD_OFFSET_Y, HEAD_SPRING),
    new CircleBody(FOOT_RADIUS, -FOOT_OFFSET_X, 0, FOOT_SPRING),
    new CircleBody(FOOT_RADIUS, FOOT_OFFSET_X, 0, FOOT_SPRING),
  ];
  moveX = 0;
  moveY = 0;
  aimX = 0;
  aimY = 1;
  shoot = false;
  /** A single shot requested by a bot, fired at the next allowed step. */
  shootOnce = false;
  shotCooldown = 0;
  /** Ticks this player's view lagged behind the server at its last input; its shots rewind that far. */
  rewindTicks = 0;
  /** The server's window for this player's claimed view age (`Simulation.setRewindWindow`). */
  rewindWindow: RewindWindow | null = null;
  /** Client id of the shot requested by the last input, fired at the next allowed step (0: none). */
  pendingShotId = 0;
  /** Nearby planets cached around (queryX, queryY); refreshed when the character leaves the box. */
  readonly nearby: Planet[] = [];
  queryX = Number.POSITIVE_INFINITY;
  queryY = Number.POSITIVE_INFINITY;
  bot: BotBrain | null = null;
  /**
   * A human's input frames waiting for their input step (`Simulation.queueInputs`); bots never
   * use it. Kept across a reconnection so the seq order holds.
   */
  readonly inputs = new InputStream();
  readonly name: string;

  constructor(
    readonly id: string,
    name: string,
    readonly team: Team,
    readonly isBot: boolean,
  ) {
    this.name = Array.from(name).slice(0, NAME_MAX_LENGTH).join('');
  }

  /** Places the character upright (frame rotated by `angle`) at rest with its feet at (x, y). */
  placeAt(x: number, y: number, angle: number): void {
    this.x = x;
    this.y = y;
    this.vx = 0;
    this.vy = 0;
    this.angle = angle;
    const c = Math.cos(angle);
    const s = Math.sin(angle);
    for (const b of this.circles) {
      b.x = x + c * b.ox - s * b.oy;
      b.y = y + s * b.ox + c * b.oy;
      b.vx = 0;
      b.vy = 0;
    }
    this.queryX = Number.POSITIVE_INFINITY;
  }

  /** Head circle (shots start here). */
  get head(): CircleBody {
    return this.circles[0];
  }
}
