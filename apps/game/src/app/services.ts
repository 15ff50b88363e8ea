import { SoundEngine } from '../audio/sound-engine.js';
import { GameSession } from '../connection/session.js';
import { FrameStats } from '../frame/frame-stats.js';
import { resolveServerUrl } from '../lobby/server-url.js';
import { createGameStore, type GameStore } from '../store/game-store.js';

/** Long-lived objects of the client (one per page), shared through React context. */
export interface Services {
  readonly store: GameStore;
  readonly sound: SoundEngine;
  readonly serverUrl: string;
  /** Frame statistics the game loop records (frame times, own shots and hits). */
  readonly frameStats: FrameStats;
  session: GameSession | null;
  /** Joins a room by id, or quick-plays with null; resolves when joined (errors land in the store). */
  join(roomId: string | null): Promise<void>;
  /** Opens a private room (unlisted; friends join by its code or invite link) and joins it. */
  createPrivate(): Promise<void>;
  leave(): void;
}

export function createServices(pageUrl: string, envServerUrl: string | undefined): Services {
  const store = createGameStore();
  const sound = new SoundEngine();
  const services: Services = {
    store,
    sound,
    serverUrl: resolveServerUrl(pageUrl, envServerUrl),
    frameStats: new FrameStats(),
    session: null,
    join: (roomId) => enter(roomId, false),
    createPrivate: () => enter(null, true),
    leave() {
      services.session?.leave();
      services.session = null;
    },
  };
  async function enter(roomId: string | null, openPrivate: boolean): Promise<void> {
    if (services.session || store.getState().connection === 'connecting') return;
    try {
      const { name } = store.getState();
      services.session = await GameSession.join(services.serverUrl, name, roomId, store, openPrivate);
      // The game screen mounts only once the session exists (its render loop needs it).
      store.getState().joined(openPrivate);
      const unsubscribe = store.subscribe((state) => {
        if (state.screen === 'lobby' && services.session) {
          services.session = null;
          unsubscribe();
        }
      });
    } catch {
      services.session = null;
    }
  }
  const applySound = () => {
    const { sound: on, music } = store.getState().settings;
    sound.configure(on, music);
  };
  applySound();
  store.subscribe((state, previous) => {
    if (state.settings !== previous.settings) applySound();
  });
  return services;
}
