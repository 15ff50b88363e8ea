/**
 * The cadence profiles the bandwidth model (bandwidth.ts) compares: what the room sends now, and
 * the rates of earlier versions kept as baselines for the before/after figures.
 */

import { MINIMAP_UNIT, VIEW_CAPS, type ViewCaps } from '@decla-red/game-core';
import { CADENCE, type Cadence } from '../src/room/cadence.js';

/** One way of spending bytes: update rates and view caps. */
export interface BandwidthProfile {
  readonly name: string;
  readonly cadence: Cadence;
  readonly caps: ViewCaps;
  /** World units per minimap coordinate step. */
  readonly minimapUnit: number;
  /**
   * `slim`: the room's events (room/fanout.ts: at most `MAX_NEARBY_EVENTS_PER_PATCH` nearby
   * ones, shooter-only fields only to the shooter) and no projectiles flying away from the screen
   * (room/visibility.ts); `full`: every nearby event with every field, every projectile in the margin.
   */
  readonly fanout: 'slim' | 'full';
}

/** What the room sends now (room/cadence.ts, game-core's view caps). */
export const CURRENT_PROFILE: BandwidthProfile = {
  name: 'now',
  cadence: CADENCE,
  caps: VIEW_CAPS,
  minimapUnit: MINIMAP_UNIT,
  fanout: 'slim',
};

/** The rates on main before the event and projectile fan-out cuts (cadence as now, full fan-out). */
export const MAIN_PROFILE: BandwidthProfile = { ...CURRENT_PROFILE, name: 'main', fanout: 'full' };

/**
 * The rates before the bandwidth work: view margin 1.2 with 48 characters, arrows at 5 Hz to 24
 * per team, projectile refresh at 5 Hz, every character every patch, minimap in 10-unit steps.
 */
export const BEFORE_PROFILE: BandwidthProfile = {
  name: 'before',
  cadence: { directions: 4, projectileRefresh: 4, offScreenCharacter: 1 },
  caps: { margin: 1.2, characters: 48, projectiles: 96, directionsPerTeam: 24 },
  minimapUnit: 10,
  fanout: 'full',
};
