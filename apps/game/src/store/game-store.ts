import { MAX_HEALTH, SCORE_LIMIT } from '@decla-red/game-core';
import { createStore, type StoreApi } from 'zustand/vanilla';
import type { GameStoreActions, GameStoreState, KillFeedEntry, RoundInfo, SelfInfo } from './game-state.js';
import { loadName, loadSettings, saveName, saveSettings } from './settings.js';

export type {
  ConnectionStatus,
  GameStoreActions,
  GameStoreState,
  KillFeedEntry,
  NetInfo,
  PlayerEntry,
  PointPopup,
  RoundInfo,
  Screen,
  SelfInfo,
} from './game-state.js';

/** How many kill-feed lines stay on screen, and for how long. */
export const KILL_FEED_LINES = 5;
export const KILL_FEED_MS = 6000;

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
