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
 * The events one client should hear about: global ones, positional ones inside its view, and every
 * event about its own character (so you always learn that you were hit or respawned far away).
 */
export function eventsFor(
  sim: Simulation,
  events: readonly SimEvent[],
  rect: ViewRect,
  selfId: string,
  margin = VIEW_MARGIN,
) {
  const out: SimEvent[] = [];
  for (const event of events) {
    const at = eventPosition(sim, event);
    const aboutSelf =
      (event.type === 'hit' && (event.targetId === selfId || event.shooterId === selfId)) ||
      (event.type === 'respawn' && event.id === selfId) ||
      (event.type === 'shot' && event.shooterId === selfId);
    if (at === null || aboutSelf || inView(rect, at.x, at.y, margin)) out.push(event);
  }
  return out;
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

/**
 * Events travel without their step number and with whole-unit coordinates and amounts: msgpack
 * sends a float as 9 bytes and a small integer as 1–3.
 */
export function compactEvent(event: SimEvent): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(event)) {
    // A shot keeps its tick: its shooter aligns its predicted projectile on it.
    if (key === 'tick' && event.type !== 'shot') continue;
    out[key] = typeof value === 'number' && !Number.isInteger(value) ? Math.round(value) : value;
  }
  return out;
}
