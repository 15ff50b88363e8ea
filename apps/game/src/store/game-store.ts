import { createStore, type StoreApi } from 'zustand/vanilla';
import { loadName, loadSettings, type Settings, saveName, saveSettings } from './settings.js';

/** Which screen is up. */
export type Screen = 'lobby' | 'game';

/** Connection to the room, as the HUD shows it (`restarting`: the server said it is shutting down). */
export type ConnectionStatus = 'idle' | 'connecting' | 'connected' | 'reconnecting' | 'restarting';

/** Scoreboard line of one character. */
export interface PlayerEntry {
  readonly id: string;
  readonly name: string;
  readonly team: number;
  readonly isBot: boolean;
  readonly kills: number;
  readonly deaths: number;
}

/** Round state shown by the score bar, the announcements and the end card. */
export interface RoundInfo {
  readonly number: number;
  readonly phase: 'playing' | 'ended';
  readonly winner: number;
  readonly nextRoundIn: number;
  readonly scores: readonly [number, number];
  readonly scoreLimit: number;
}

/** Own character's status (the rest of it is drawn, not stored). */
export interface SelfInfo {
  readonly id: string | null;
  readonly team: number;
  readonly alive: boolean;
  readonly health: number;
  readonly respawnIn: number;
}

/** A "+1" over a planet whose team scored. */
export interface PointPopup {
  readonly key: number;
  readonly planetId: string;
  readonly team: number;
  readonly at: number;
}

export interface GameStoreState {
  screen: Screen;
  name: string;
  /** Shown on the landing page after a failed join or a lost connection. */
  lobbyMessage: string | null;
  connection: ConnectionStatus;
  roomName: string;
  settings: Settings;
  self: SelfInfo;
  round: RoundInfo;
  /** Players by id; replaced (not mutated) only when a line changed. */
  players: Readonly<Record<string, PlayerEntry>>;
  popups: readonly PointPopup[];
}

export interface GameStoreActions {
  setName(name: string): void;
  setSetting<K extends keyof Settings>(key: K, value: Settings[K]): void;
  patch(partial: Partial<GameStoreState>): void;
  addPopup(planetId: string, team: number, at: number): void;
  prunePopups(before: number): void;
  resetGame(): void;
}

export type GameStore = StoreApi<GameStoreState & GameStoreActions>;

export const INITIAL_ROUND: RoundInfo = {
  number: 1,
  phase: 'playing',
  winner: -1,
  nextRoundIn: 0,
  scores: [0, 0],
  scoreLimit: 1000,
};
export const INITIAL_SELF: SelfInfo = { id: null, team: 0, alive: false, health: 100, respawnIn: 0 };

let popupKey = 0;

/** Creates the client store; `main.tsx` makes one, tests make their own. */
export function createGameStore(): GameStore {
  return createStore<GameStoreState & GameStoreActions>()((set, get) => ({
    screen: 'lobby',
    name: loadName(),
    lobbyMessage: null,
    connection: 'idle',
    roomName: '',
    settings: loadSettings(),
    self: INITIAL_SELF,
    round: INITIAL_ROUND,
    players: {},
    popups: [],
    setName(name) {
      saveName(name);
      set({ name });
    },
    setSetting(key, value) {
      const settings = { ...get().settings, [key]: value };
      saveSettings(settings);
      set({ settings });
    },
    patch(partial) {
      set(partial);
    },
    addPopup(planetId, team, at) {
      popupKey += 1;
      set({ popups: [...get().popups, { key: popupKey, planetId, team, at }] });
    },
    prunePopups(before) {
      const popups = get().popups;
      if (popups.some((p) => p.at < before)) set({ popups: popups.filter((p) => p.at >= before) });
    },
    resetGame() {
      set({ self: INITIAL_SELF, round: INITIAL_ROUND, players: {}, popups: [], roomName: '' });
    },
  }));
}
