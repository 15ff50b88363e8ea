import type { FrameState } from '../frame/frame.js';
import type { Services } from './services.js';

/** Frame statistics the game screen records for tests and the benchmark. */
export const renderStats = {
  frames: 0,
  lastFrameMs: 0,
  frameTimes: [] as number[],
  /** Shots the own character fired (predicted: counted when drawn), hits it took and landed. */
  shotsFired: 0,
  hitsTaken: 0,
  hitsLanded: 0,
  statsSent: 0,
  /** Radiance cascades the world's last frame ran (0: direct lighting only; see the GI setting). */
  giCascades: 0,
};

/**
 * `window.__game`: read-only access to the store and the current frame for browser tests, plus
 * `dropConnection()` to simulate a network drop. Harmless in production (no secrets, no cheats).
 */
export interface GameTestHook {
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
  stats: typeof renderStats;
  /** Closes the socket like a network drop; `spoil` also breaks the reconnection token so it fails. */
  dropConnection(spoil?: boolean): void;
  serverUrl: string;
}

export function installTestHook(services: Services): void {
  const hook: GameTestHook = {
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
    stats: renderStats,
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
  (window as unknown as { __game: GameTestHook }).__game = hook;
}
