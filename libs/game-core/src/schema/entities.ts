import { Schema, type } from '@colyseus/schema';

/** Units of `CharacterState.c0x` … `c2y`: circle offsets travel in steps of 2 world units. */
export const CIRCLE_OFFSET_UNIT = 2;
/** `CharacterState.angle` is radians × this, rounded (int16). */
export const ANGLE_SCALE = 10_000;
/** Units of `CharacterState.vx`/`vy`: world units per second × this (int8, ±1270 u/s). */
export const VELOCITY_UNIT = 10;

/**
 * One character as clients see it. Positions are world units (y up). The three circles are sent in
 * the character's own frame (rotation removed) in steps of {@link CIRCLE_OFFSET_UNIT}, so a
 * character walking steadily only changes `x`, `y`, `vx`, `vy` and `angle` between patches.
 *
 * World position of circle i: `(x, y) + rotate(CIRCLE_OFFSET_UNIT · (cix, ciy), angle / ANGLE_SCALE)`
 * with `rotate((a, b), θ) = (a·cosθ − b·sinθ, a·sinθ + b·cosθ)`. Radii: head 50, feet 20.
 */
export class CharacterState extends Schema {
  @type('string') id = '';
  @type('uint8') team = 0;
  @type('boolean') alive = true;
  /** Whole health points, 0–100. */
  @type('uint8') health = 100;
  @type('float32') x = 0;
  @type('float32') y = 0;
  /** Velocity in {@link VELOCITY_UNIT}s of units per second, for extrapolation between patches. */
  @type('int8') vx = 0;
  @type('int8') vy = 0;
  /** Rotation of "up" from +y, counter-clockwise, in radians × {@link ANGLE_SCALE} (int16). */
  @type('int16') angle = 0;
  /** Head, left foot, right foot centres in the character frame, in {@link CIRCLE_OFFSET_UNIT}s. */
  @type('int8') c0x = 0;
  @type('int8') c0y = 0;
  @type('int8') c1x = 0;
  @type('int8') c1y = 0;
  @type('int8') c2x = 0;
  @type('int8') c2y = 0;
  /** Whole seconds until respawn while dead, else 0. */
  @type('uint8') respawnIn = 0;
}

/**
 * A projectile. It flies straight (no gravity), so `x`, `y` and `strength` are refreshed only a few
 * times a second and on every bounce (when `vx`/`vy` change): extrapolate `x + vx·t`, `y + vy·t`
 * from the moment they last changed, and fade strength by 20/s. Radius is a rules constant.
 */
export class ProjectileState extends Schema {
  @type('string') id = '';
  @type('uint8') team = 0;
  @type('float32') x = 0;
  @type('float32') y = 0;
  @type('int16') vx = 0;
  @type('int16') vy = 0;
  /** Remaining strength (= damage it would do), whole points. */
  @type('uint8') strength = 0;
  /**
   * Server tick (`state.tick`, modulo 65 536) that `x`/`y` were written at: they are refreshed only
   * a few times a second, so a projectile entering a client's view brings older values, which the
   * client flies on from this tick to arrive with the current position.
   */
  @type('uint16') at = 0;
}

/** A planet. `shape` never changes during a round; `ownership` moves as teams conquer it. */
export class PlanetState extends Schema {
  @type('string') id = '';
  @type('float32') x = 0;
  @type('float32') y = 0;
  @type('float32') radius = 0;
  /**
   * JSON of the game-core `PlanetShape` (world-space vertices and outline noise), exactly what the
   * server collides with; parse once per planet and draw it with the shared SDF.
   */
  @type('string') shape = '';
  /** 0 = decla … 1 = red; neutral while |ownership − 0.5| < 0.1. */
  @type('float32') ownership = 0.5;
}

/** A lamp: a static coloured light. */
export class LampState extends Schema {
  @type('string') id = '';
  @type('float32') x = 0;
  @type('float32') y = 0;
  /** CSS colour, e.g. `#ffd28a`. */
  @type('string') color = '#ffffff';
  @type('float32') intensity = 1;
}

/** What only the owning client sees of its own character (in `GameState.self`, keyed by its id). */
export class SelfState extends Schema {
  /** Whole energy points, 0–80; a shot takes half. */
  @type('uint8') energy = 0;
}

/** Scoreboard entry of one character (human or bot); visible to every client. */
export class PlayerInfo extends Schema {
  @type('string') id = '';
  @type('string') name = '';
  @type('uint8') team = 0;
  @type('boolean') isBot = false;
  /** False while a human is away inside the reconnection window. */
  @type('boolean') connected = true;
  @type('uint16') kills = 0;
  @type('uint16') deaths = 0;
  /** Planets captured while standing on them. */
  @type('uint16') captures = 0;
  /** Round trip the client last reported, ms (0 for bots and until the first report). */
  @type('uint16') ping = 0;
}
