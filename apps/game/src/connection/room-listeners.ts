import type { Room } from '@colyseus/sdk';
import {
  type DirectionsMessage,
  type GameState,
  type MinimapMessage,
  ServerMessage,
  type SimEvent,
  type WelcomeMessage,
} from '@decla-red/game-core';
import type { ShotPredictor } from '../prediction/shot-predictor.js';
import type { GameStore } from '../store/game-store.js';

/** What the room's messages change in a session (a `GameSession`). */
export interface MessageTarget {
  selfId: string;
  team: number;
  /** Who killed the own character, until it respawns (kill cam). */
  killerId: string | null;
  minimap: MinimapMessage | null;
  directions: DirectionsMessage;
  readonly shots: ShotPredictor;
  /** Hands events on to the session's listeners (sound, feed, pop-ups). */
  emit(events: readonly SimEvent[]): void;
  /** The connection came back: forget what was predicted and buffered. */
  reconnected(): void;
}

/**
 * Registers the handlers of every server message and connection event of `room` (all but the
 * state patches and leaving, which the session handles itself). Malformed payloads are ignored.
 */
export function listenToRoom(room: Room<unknown, GameState>, store: GameStore, target: MessageTarget): void {
  room.onMessage(ServerMessage.welcome, (m: WelcomeMessage) => {
    target.selfId = m.characterId;
    target.team = m.team;
    store.getState().welcomed(m.privateRoom === true);
  });
  room.onMessage(ServerMessage.directions, (m: DirectionsMessage) => {
    target.directions = m;
  });
  room.onMessage(ServerMessage.events, (events: SimEvent[]) => {
    if (!Array.isArray(events)) return;
    const selfId = target.selfId;
    for (const e of events) {
      if (e.type === 'kill' && e.victimId === selfId && e.killerId !== selfId) target.killerId = e.killerId;
      if (e.type === 'respawn' && e.id === selfId) target.killerId = null;
    }
    // Own shots were played when fired (predicted): their server events only match them up.
    target.emit(target.shots.onEvents(events, selfId));
  });
  room.onMessage(ServerMessage.minimap, (m: MinimapMessage) => {
    if (m && Array.isArray(m.owners) && Array.isArray(m.allies)) target.minimap = m;
  });
  room.onMessage(ServerMessage.rejected, () => {
    // Rejections are counted by the server; nothing for the player to do.
  });
  // The room closes (4001) right after this; the banner says why until it does.
  room.onMessage(ServerMessage.shutdown, () => store.getState().restarting());
  room.onDrop(() => store.getState().dropped());
  room.onReconnect(() => {
    target.reconnected();
    store.getState().connected();
  });
}
