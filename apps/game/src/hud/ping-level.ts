import { MAX_REWIND_MS } from '@decla-red/game-core';

/** How far in the past the client draws other players (its SnapshotBuffer's default `delayMs`). */
const VIEW_DELAY_MS = 100;

/**
 * Round trips up to this are fully lag-compensated: a shot's view age (one round trip plus the
 * 100 ms interpolation delay) stays within the server's rewind bound ({@link MAX_REWIND_MS},
 * 250 ms), so what you hit on screen is what the server hits. 150 ms.
 */
export const FULL_COMPENSATION_RTT_MS = MAX_REWIND_MS - VIEW_DELAY_MS;

/** Round trips past the rewind bound itself (250 ms): targets must be led by the excess. */
export const BAD_PING_MS = MAX_REWIND_MS;

/** How a round trip reads: green (fully compensated), amber (partly), red (past the bound). */
export type PingLevel = 'good' | 'fair' | 'bad';

/** The level of a round trip in ms (0: not measured yet, reads as good). */
export function pingLevel(pingMs: number): PingLevel {
  if (pingMs > BAD_PING_MS) return 'bad';
  if (pingMs > FULL_COMPENSATION_RTT_MS) return 'fair';
  return 'good';
}
