import {
  type DirectionsMessage,
  type OffscreenCharacter,
  type SimEvent,
  type Simulation,
  VIEW_MARGIN,
  type ViewRect,
} from '@decla-red/game-core';

/** Whether a point lies inside `rect` grown by the view margin (what `viewFor` sends). */
export function inView(rect: ViewRect, x: number, y: number, margin = VIEW_MARGIN): boolean {
  const hw = (rect.width * margin) / 2;
  const hh = (rect.height * margin) / 2;
  return Math.abs(x - rect.x) <= hw && Math.abs(y - rect.y) <= hh;
}

/** Where an event happened, or null for events every client gets (kills, captures, rounds). */
function eventPosition(sim: Simulation, event: SimEvent): { x: number; y: number } | null {
  switch (event.type) {
    case 'shot':
    case 'hit':
    case 'respawn':
      return event;
    case 'point':
      return sim.world.planets[event.planetId] ?? null;
    default:
      return null;
  }
}

/**
 * Most positional events about others (shots, hits, respawns, points) one client gets per patch,
 * the nearest to its view centre: a crowd of 30 fighters fires ~10 shots per 50 ms patch, which
 * sound as one burst anyway, and shot events were the largest message at 64 players
 * (bench/bandwidth.ts). Events about the client itself and global ones are never capped.
 */
export const MAX_NEARBY_EVENTS_PER_PATCH = 6;

/**
 * The events one client should hear about: global ones, every event about its own character (so
 * you always learn that you were hit or respawned far away), and positional ones inside its view,
 * at most `maxNearby` of those (the nearest to the view centre, kept in their order).
 */
export function eventsFor(
  sim: Simulation,
  events: readonly SimEvent[],
  rect: ViewRect,
  selfId: string,
  margin = VIEW_MARGIN,
  maxNearby = MAX_NEARBY_EVENTS_PER_PATCH,
) {
  const keep = new Set<SimEvent>();
  const nearby: { event: SimEvent; d: number }[] = [];
  for (const event of events) {
    const at = eventPosition(sim, event);
    const aboutSelf =
      (event.type === 'hit' && (event.targetId === selfId || event.shooterId === selfId)) ||
      (event.type === 'respawn' && event.id === selfId) ||
      (event.type === 'shot' && event.shooterId === selfId);
    if (at === null || aboutSelf) keep.add(event);
    else if (inView(rect, at.x, at.y, margin)) {
      nearby.push({ event, d: (at.x - rect.x) ** 2 + (at.y - rect.y) ** 2 });
    }
  }
  if (nearby.length > maxNearby) nearby.sort((a, b) => a.d - b.d);
  for (const n of nearby.slice(0, maxNearby)) keep.add(n.event);
  return events.filter((e) => keep.has(e));
}

/** Whole degrees in [0, 360) of a direction, 0 = +x, counter-clockwise. */
export function degrees(dx: number, dy: number): number {
  const deg = Math.round((Math.atan2(dy, dx) * 180) / Math.PI);
  return (deg + 360) % 360;
}

/** Builds the `directions` message from `viewFor`'s offscreen list, split into allies and enemies. */
export function directionsFor(offscreen: readonly OffscreenCharacter[], team: number): DirectionsMessage {
  const allies: number[] = [];
  const enemies: number[] = [];
  for (const other of offscreen) (other.team === team ? allies : enemies).push(degrees(other.dx, other.dy));
  return { allies, enemies };
}

/** Fields only the shooter of a shot uses (to match its predicted projectile, client-side). */
const SHOOTER_ONLY = new Set(['projectileId', 'shotId']);

/**
 * Events travel with whole-unit coordinates and amounts (msgpack sends a float as 9 bytes and a
 * small integer as 1–3) and without the fields their receiver does not use: no step number (an own
 * shot keeps it: its shooter aligns its predicted projectile on it), and shots and hits reach
 * others without `projectileId` and `shotId`, which only the shooter matches. So others' `shot`
 * events carry type, shooterId, x, y and strength; their `hit` events type, shooterId, targetId,
 * damage, x and y.
 */
export function compactEvent(event: SimEvent, selfId?: string): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  const shooter = (event.type === 'shot' || event.type === 'hit') && event.shooterId === selfId;
  const ownShot = shooter && event.type === 'shot';
  const others = (event.type === 'shot' || event.type === 'hit') && !shooter;
  for (const [key, value] of Object.entries(event)) {
    if (key === 'tick' && !ownShot) continue;
    if (others && SHOOTER_ONLY.has(key)) continue;
    out[key] = typeof value === 'number' && !Number.isInteger(value) ? Math.round(value) : value;
  }
  return out;
}
