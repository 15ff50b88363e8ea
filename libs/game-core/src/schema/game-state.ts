import { MapSchema, Schema, type, view } from '@colyseus/schema';
import {
  CharacterState,
  LampState,
  PlanetState,
  PlayerInfo,
  ProjectileState,
  SelfState,
} from './entities.js';

/** Round and score, shared by every client. */
export class RoundStatus extends Schema {
  /** Counts up from 1 in the room's lifetime. */
  @type('uint16') number = 1;
  /** `'playing'` or `'ended'` (end card, a new world follows). */
  @type('string') phase = 'playing';
  /** Winning team while `phase` is `'ended'`, else −1. */
  @type('int8') winner = -1;
  /** Whole seconds until the next round while ended, else 0. */
  @type('uint8') nextRoundIn = 0;
  @type('uint32') scoreDecla = 0;
  @type('uint32') scoreRed = 0;
  @type('uint32') scoreLimit = 1000;
  /** Seed and radius of this round's world. */
  @type('uint32') seed = 0;
  @type('float32') worldSize = 8000;
}

/**
 * Root state of a decla.red room. Entity maps are `@view()`: a client receives only the entries the
 * server added to its StateView (those near its fair view). `players` and `round` go to everyone.
 * Maps are keyed by entity id.
 */
export class GameState extends Schema {
  @type(RoundStatus) round = new RoundStatus();
  /** Share of real time the room spends simulating, % over the last second (100: falling behind). */
  @type('uint8') tickLoad = 0;
  /**
   * Simulation tick this state shows (set at each patch). Clients interpolate it with the entities
   * and send it back as `viewTick` with their input, for lag compensation.
   */
  @type('uint32') tick = 0;
  @type({ map: PlayerInfo }) players = new MapSchema<PlayerInfo>();
  @view() @type({ map: CharacterState }) characters = new MapSchema<CharacterState>();
  @view() @type({ map: ProjectileState }) projectiles = new MapSchema<ProjectileState>();
  @view() @type({ map: PlanetState }) planets = new MapSchema<PlanetState>();
  @view() @type({ map: LampState }) lamps = new MapSchema<LampState>();
  /** Each client's view holds only its own entry (keyed by its character id). */
  @view() @type({ map: SelfState }) self = new MapSchema<SelfState>();
}
