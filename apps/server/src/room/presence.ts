import { type Client, CloseCode } from '@colyseus/core';
import type { GameState, Simulation } from '@decla-red/game-core';
import { inputFrame } from '@decla-red/game-core';
import type { Session } from './session.js';

/**
 * Close codes after which a dropped client gets no reconnection window: 4002 is how Colyseus and
 * this room drop floods and invalid frames; 4001 is a server shutdown (the room is going away). (An
 * oversized frame shows up as 1006, like a network loss, so it keeps its window; it can do nothing
 * with it but come back politely.)
 */
const NO_RECONNECT_CODES = new Set<number>([CloseCode.WITH_ERROR, CloseCode.SERVER_SHUTDOWN]);

/** True when a client dropped with `code` keeps its seat for a reconnection window. */
export function keepsSeat(code: number | undefined): boolean {
  return code === undefined || !NO_RECONNECT_CODES.has(code);
}

/**
 * A player's connection dropped: the character stands still while away (it stays in the world and
 * keeps team and score) and the scoreboard shows it away.
 */
export function markAway(sim: Simulation, state: GameState, session: Session): void {
  session.connected = false;
  session.queue.length = 0;
  sim.clearInputs(session.id);
  sim.setInput(session.id, inputFrame());
  const player = state.players.get(session.id);
  if (player) player.connected = false;
}

/** A dropped player is back on a new connection (`client`), with a fresh view and welcome. */
export function markBack(state: GameState, session: Session, client: Client): void {
  session.bind(client);
  const player = state.players.get(session.id);
  if (player) player.connected = true;
}
