import type { Settings } from './settings.js';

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
  /** Newest last, at most `KILL_FEED_LINES` (game-store.ts). */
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
