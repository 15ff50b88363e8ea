import type { ViewRect } from '@decla-red/game-core';

/**
 * How often each kind of per-client data goes out, in patches (20 Hz by default). Measured with
 * `pnpm bench:server -- --scale` (see the README's bandwidth figures): these are where the bytes go
 * after the characters themselves.
 */
export const CADENCE: Cadence = {
  /** Arrows to off-screen characters: 2.5 Hz; the client eases the arrows between updates. */
  directions: 8,
  /** Projectile position and strength refresh between bounces: 2 Hz (they fly straight). */
  projectileRefresh: 10,
  /** Characters on nobody's screen (only in view margins, or unseen): every other patch, 10 Hz. */
  offScreenCharacter: 2,
};

/** Patches between two sends of each kind (see {@link CADENCE}). */
export interface Cadence {
  readonly directions: number;
  readonly projectileRefresh: number;
  readonly offScreenCharacter: number;
}

/** Which per-client messages are due at patch number `patch` (counting from 0). */
export function duePatchMessages(
  patch: number,
  patchRate: number,
  cadence: Cadence = CADENCE,
): { directions: boolean; minimap: boolean } {
  return {
    directions: patch % cadence.directions === 0,
    // Planet owners and allies for the minimap once a second.
    minimap: patch % Math.max(1, Math.round(patchRate)) === 0,
  };
}

/** Circles of a character stay within this of its origin (game-core's interest uses the same reach). */
const CHARACTER_REACH = 200;

/**
 * True when (x, y) is on at least one client's screen: inside a view rectangle itself (not only
 * its margin ring), with the character's reach. Such characters are written every patch, the rest
 * at {@link CADENCE.offScreenCharacter}: whoever gets them sees them only past the edge, where a
 * 10 Hz step is invisible, and a character seen by nobody costs only the write.
 */
export function onAnyScreen(screens: readonly ViewRect[], x: number, y: number): boolean {
  for (const r of screens) {
    if (
      Math.abs(x - r.x) <= r.width / 2 + CHARACTER_REACH &&
      Math.abs(y - r.y) <= r.height / 2 + CHARACTER_REACH
    ) {
      return true;
    }
  }
  return false;
}

/** A stable offset in [0, periodMs) from the room id: each room's patch timer starts at its own phase. */
export function phaseOf(roomId: string, periodMs: number): number {
  let hash = 0;
  for (let i = 0; i < roomId.length; i++) hash = (hash * 31 + roomId.charCodeAt(i)) >>> 0;
  return hash % Math.max(1, Math.floor(periodMs));
}

/**
 * Starts a room's patch timer at its own phase: rooms created together would otherwise encode
 * their patches in the same instant, so each waits {@link phaseOf} its id before `start(periodMs)`
 * (which sets Colyseus' patch rate). `report` gets anything `start` throws (a timer callback must
 * not throw into the process).
 */
export function phasedPatchTimer(
  roomId: string,
  patchRate: number,
  start: (periodMs: number) => void,
  report: (error: unknown) => void,
): NodeJS.Timeout {
  const periodMs = 1000 / patchRate;
  return setTimeout(
    () => {
      try {
        start(periodMs);
      } catch (error) {
        report(error);
      }
    },
    phaseOf(roomId, periodMs),
  );
}
