import type { Services } from '../app/services.js';
import type { FrameState } from '../frame/frame.js';
import type { FrameStatsView } from '../frame/frame-stats.js';

/** localStorage key that turns the debug handle on for every page load of this origin. */
export const DEBUG_STORAGE_KEY = 'decla.red/debug';

/**
 * `window.__game`, the client's debug handle: read access to the store, the current frame, the
 * connection and the frame statistics, plus `dropConnection()` to rehearse a network drop. It is
 * off unless asked for (see {@link debugRequested}); browser tests and the frame-time benchmark
 * turn it on. It holds no secrets and gives no advantage: everything it shows is on screen or in
 * the messages the client receives anyway.
 */
export interface DebugHandle {
  state(): ReturnType<Services['store']['getState']>;
  frame(): FrameState | null;
  selfId(): string | null;
  /** Id (the shareable room code) of the joined room, or null in the lobby. */
  roomId(): string | null;
  rtt(): number;
  /** Own shots in flight in the client's prediction, and how many the server matched or refused. */
  predictedShots(): { inFlight: number; matched: number; refused: number };
  /** Projectiles in the received state, and other players' ones the client flies (remote-projectiles.ts). */
  projectiles(): { schema: number; flown: number };
  /** A fresh copy of the frame statistics at each read. */
  readonly stats: FrameStatsView;
  /** Closes the socket like a network drop; `spoil` also breaks the reconnection token so it fails. */
  dropConnection(spoil?: boolean): void;
  serverUrl: string;
}

/** Whether the page asked for the debug handle: `?debug` in its URL, or the localStorage flag set. */
export function debugRequested(pageUrl: string, storage: Pick<Storage, 'getItem'> | null): boolean {
  if (new URL(pageUrl).searchParams.has('debug')) return true;
  try {
    return storage?.getItem(DEBUG_STORAGE_KEY) === '1';
  } catch {
    // Storage can be blocked (privacy settings); then only the query turns it on.
    return false;
  }
}

/** Builds the debug handle over the page's services (reads them at call time, never copies). */
export function createDebugHandle(services: Services): DebugHandle {
  return {
    state: () => services.store.getState(),
    frame: () => services.session?.frame ?? null,
    selfId: () => services.session?.selfId ?? null,
    roomId: () => services.session?.room.roomId ?? null,
    rtt: () => services.session?.rtt ?? 0,
    predictedShots: () => {
      const shots = services.session?.shots;
      return { inFlight: shots?.size ?? 0, matched: shots?.matched ?? 0, refused: shots?.refused ?? 0 };
    },
    projectiles: () => ({
      schema: services.session?.room.state?.projectiles?.size ?? 0,
      flown: services.session?.remote?.size ?? 0,
    }),
    get stats() {
      return services.frameStats.view();
    },
    dropConnection: (spoil = false) => {
      const room = services.session?.room;
      if (!room) return;
      if (spoil) {
        room.reconnectionToken = `${room.roomId}:not-a-token`;
        room.reconnection.maxRetries = 2;
      }
      // Closing the socket without the leave handshake is what a network drop looks like.
      const transport = room.connection.transport as { ws?: WebSocket } | undefined;
      transport?.ws?.close(4010);
    },
    serverUrl: services.serverUrl,
  };
}
