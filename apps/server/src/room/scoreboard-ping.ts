import type { Session } from './session.js';

/** How often the scoreboard's ping of a player follows the server's measurement, ms. */
export const SCOREBOARD_PING_MS = 2000;

/**
 * The ping the scoreboard shows for a session: the round trip the server measures itself
 * (WebSocket ping frames every 500 ms, smoothed; latency-estimate.ts), which is also what its shots
 * are lag-compensated by; before the first pong, what the client last reported (its 15 s stats).
 * Rounded, within the schema's uint16.
 */
export function scoreboardPing(session: Pick<Session, 'latency' | 'ping'>): number {
  const measured = session.latency.samples > 0 ? session.latency.srtt : session.ping;
  return Math.min(65535, Math.max(0, Math.round(measured)));
}

/** Whether patch number `patch` refreshes the scoreboard pings (every {@link SCOREBOARD_PING_MS}). */
export function scoreboardPingDue(patch: number, patchRate: number): boolean {
  const every = Math.max(1, Math.round((patchRate * SCOREBOARD_PING_MS) / 1000));
  return patch % every === 0;
}
