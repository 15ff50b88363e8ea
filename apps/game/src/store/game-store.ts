import { MAX_HEALTH, SCORE_LIMIT } from '@decla-red/game-core';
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
  /** Planets captured while standing on them. */
  readonly captures: number;
  /** Round trip the player's client reported, ms (0: unknown or a bot). */
  readonly ping: number;
}

/** One line of the kill feed: names and teams as they were when it happened. */
export interface KillFeedEntry {
  readonly key: number;
  readonly at: number;
  readonly killer: { readonly name: string; readonly team: number; readonly isBot: boolean } | null;
  readonly victim: { readonly name: string; readonly team: number; readonly isBot: boolean };
  /** The kill involves you (as killer or victim): highlighted. */
  readonly mine: boolean;
}

/** Connection health for the corner read-out. */
export interface NetInfo {
  /** Smoothed round trip, ms (0 until the first ping). */
  readonly ping: number;
  /** Share of real time the server spends simulating, % (100: it falls behind). */
  readonly serverLoad: number;
}

/** How many kill-feed lines stay on screen, and for how long. */
export const KILL_FEED_LINES = 5;
export const KILL_FEED_MS = 6000;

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
  /** While dead: the killer the camera follows (kill cam), else null. */
  readonly watching: string | null;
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
  /** Newest last, at most {@link KILL_FEED_LINES}. */
  killFeed: readonly KillFeedEntry[];
  net: NetInfo;
  /** The scoreboard is held open (Tab) or toggled (button on phones). */
  scoreboardOpen: boolean;
  /** The room is private (unlisted; friends join by its code): opened so here, or told by the server. */
  privateRoom: boolean;
}

export interface GameStoreActions {
  setName(name: string): void;
  setSetting<K extends keyof Settings>(key: K, value: Settings[K]): void;
  /** A join started: the lobby shows "Joining…". */
  joining(): void;
  /** A join failed: back to the lobby with why. */
  joinFailed(message: string): void;
  /** Joined a room (the session exists): the game screen mounts. */
  joined(privateRoom: boolean): void;
  /** The server's welcome: whether the room is private, told to everyone in it (friends too). */
  welcomed(privateRoom: boolean): void;
  /** The connection is up (first join, or a reconnection succeeded). */
  connected(): void;
  /** The socket dropped; the client is trying to reconnect. */
  dropped(): void;
  /** The server said it is shutting down. */
  restarting(): void;
  /** Left the room (on purpose, or the server closed it): back to the lobby, with why if known. */
  left(message: string | null): void;
  /** State patches: a new round state, scoreboard lines or own status. */
  roundChanged(round: RoundInfo): void;
  playersChanged(players: Readonly<Record<string, PlayerEntry>>): void;
  selfChanged(self: SelfInfo): void;
  addPopup(planetId: string, team: number, at: number): void;
  prunePopups(before: number): void;
  /** A kill event arrived: adds a feed line with the names and teams known now. */
  killed(killerId: string, victimId: string, selfId: string, at: number): void;
  /** Drops feed lines older than `before`. */
  pruneKillFeed(before: number): void;
  /** New round-trip or server-load reading. */
  netMeasured(net: Partial<NetInfo>): void;
  /** Opens or closes the scoreboard (no argument: toggles). */
  showScoreboard(open?: boolean): void;
}

export type GameStore = StoreApi<GameStoreState & GameStoreActions>;

export const INITIAL_ROUND: RoundInfo = {
  number: 1,
  phase: 'playing',
  winner: -1,
  nextRoundIn: 0,
  scores: [0, 0],
  scoreLimit: SCORE_LIMIT,
};
export const INITIAL_SELF: SelfInfo = {
  id: null,
  team: 0,
  alive: false,
  health: MAX_HEALTH,
  respawnIn: 0,
  watching: null,
};

let popupKey = 0;
let killKey = 0;

/** The per-game part of the state, as it is before joining and after leaving a room. */
function freshGame(): Pick<
  GameStoreState,
  'self' | 'round' | 'players' | 'popups' | 'killFeed' | 'net' | 'scoreboardOpen' | 'roomName' | 'privateRoom'
> {
  return {
    self: INITIAL_SELF,
    round: INITIAL_ROUND,
    players: {},
    popups: [],
    killFeed: [],
    net: { ping: 0, serverLoad: 0 },
    scoreboardOpen: false,
    roomName: '',
    privateRoom: false,
  };
}

/** Creates the client store; `main.tsx` makes one, tests make their own. */
export function createGameStore(): GameStore {
  return createStore<GameStoreState & GameStoreActions>()((set, get) => ({
    screen: 'lobby',
    name: loadName(),
    lobbyMessage: null,
    connection: 'idle',
    settings: loadSettings(),
    ...freshGame(),
    setName(name) {
      saveName(name);
      set({ name });
    },
    setSetting(key, value) {
      const settings = { ...get().settings, [key]: value };
      saveSettings(settings);
      set({ settings });
    },
    joining() {
      set({ connection: 'connecting', lobbyMessage: null });
    },
    joinFailed(message) {
      set({ connection: 'idle', screen: 'lobby', lobbyMessage: message });
    },
    joined(privateRoom) {
      set({ screen: 'game', privateRoom });
    },
    welcomed(privateRoom) {
      set({ privateRoom });
    },
    connected() {
      set({ connection: 'connected' });
    },
    dropped() {
      set({ connection: 'reconnecting' });
    },
    restarting() {
      set({ connection: 'restarting' });
    },
    left(message) {
      set({ ...freshGame(), screen: 'lobby', connection: 'idle', lobbyMessage: message });
    },
    roundChanged(round) {
      set({ round });
    },
    playersChanged(players) {
      set({ players });
    },
    selfChanged(self) {
      set({ self });
    },
    addPopup(planetId, team, at) {
      popupKey += 1;
      set({ popups: [...get().popups, { key: popupKey, planetId, team, at }] });
    },
    prunePopups(before) {
      const popups = get().popups;
      if (popups.some((p) => p.at < before)) set({ popups: popups.filter((p) => p.at >= before) });
    },
    killed(killerId, victimId, selfId, at) {
      const { players } = get();
      const who = (id: string) => {
        const p = players[id];
        return p ? { name: p.name, team: p.team, isBot: p.isBot } : null;
      };
      const victim = who(victimId) ?? { name: '?', team: 0, isBot: false };
      killKey += 1;
      const line: KillFeedEntry = {
        key: killKey,
        at,
        killer: killerId && killerId !== victimId ? who(killerId) : null,
        victim,
        mine: killerId === selfId || victimId === selfId,
      };
      set({ killFeed: [...get().killFeed, line].slice(-KILL_FEED_LINES) });
    },
    pruneKillFeed(before) {
      const feed = get().killFeed;
      if (feed.some((k) => k.at < before)) set({ killFeed: feed.filter((k) => k.at >= before) });
    },
    netMeasured(net) {
      const current = get().net;
      const next = { ...current, ...net };
      if (next.ping !== current.ping || next.serverLoad !== current.serverLoad) set({ net: next });
    },
    showScoreboard(open) {
      set({ scoreboardOpen: open ?? !get().scoreboardOpen });
    },
  }));
}
