import {
  clampViewArea,
  type GameState,
  type OffscreenCharacter,
  ServerMessage,
  type SimEvent,
  type Simulation,
  type ViewRect,
  viewFocus,
  type WelcomeMessage,
} from '@decla-red/game-core';
import type { ResolvedRoomOptions } from '../config/room-options.js';
import { duePatchMessages } from './cadence.js';
import { compactEvent, directionsFor, eventsFor } from './fanout.js';
import { minimapFor } from './minimap.js';
import { scoreboardPing, scoreboardPingDue } from './scoreboard-ping.js';
import type { Session } from './session.js';
import { visibleEntities } from './visibility.js';

/** What the per-client patch work reads from its room. */
export interface ClientsContext {
  readonly sim: Simulation;
  readonly state: GameState;
  readonly config: Pick<ResolvedRoomOptions, 'physicsRate' | 'patchRate'>;
  /** The room was opened privately (every player's welcome says so). */
  readonly privateRoom: boolean;
}

/** A client's view rectangle: its bounded size around the character it watches (`viewFocus`). */
export function viewRectOf(sim: Simulation, session: Session): ViewRect {
  const focus = viewFocus(sim, session.id);
  return clampViewArea({
    x: focus?.x ?? 0,
    y: focus?.y ?? 0,
    width: session.interest.width,
    height: session.interest.height,
  });
}

/** Moves a client's StateView to what its view holds now; returns the view and the off-screen rest. */
export function updateInterest(
  ctx: ClientsContext,
  session: Session,
): { rect: ViewRect; offscreen: readonly OffscreenCharacter[] } {
  const rect = viewRectOf(ctx.sim, session);
  const seen = ctx.sim.viewFor(rect);
  session.interest.update(
    visibleEntities(ctx.state, seen, session.id, rect, (e) => session.interest.sees(e)),
  );
  return { rect, offscreen: seen.offscreen };
}

/** Tells a client who it is and how the room runs (after joining and after every reconnection). */
export function sendWelcome(ctx: ClientsContext, session: Session): void {
  session.needsWelcome = false;
  const rect = viewRectOf(ctx.sim, session);
  const message: WelcomeMessage = {
    characterId: session.id,
    team: ctx.sim.character(session.id)?.team ?? 0,
    viewWidth: rect.width,
    viewHeight: rect.height,
    physicsRate: ctx.config.physicsRate,
    patchRate: ctx.config.patchRate,
    privateRoom: ctx.privateRoom,
  };
  session.client.send(ServerMessage.welcome, message);
}

/**
 * The per-client part of a patch, for every connected session: its ping into the scoreboard, the
 * welcome when due, its view, the events it should hear, and the arrows and minimap at their own
 * rates (room/cadence.ts). `patch` counts the room's patches from 0.
 */
export function patchClients(
  ctx: ClientsContext,
  sessions: Iterable<Session>,
  events: readonly SimEvent[],
  patch: number,
): void {
  const { sim, state } = ctx;
  const due = duePatchMessages(patch, ctx.config.patchRate);
  const minimap = due.minimap ? minimapFor(sim) : null;
  const pingDue = scoreboardPingDue(patch, ctx.config.patchRate);
  for (const session of sessions) {
    if (!session.connected) continue;
    const info = state.players.get(session.id);
    // The server's own round-trip measurement, every 2 s (scoreboard-ping.ts).
    const ping = info && pingDue ? scoreboardPing(session) : undefined;
    if (info && ping !== undefined && info.ping !== ping) info.ping = ping;
    // Sent with the first patch, not in onJoin, so a client's handlers registered right after
    // `joinOrCreate` resolves still see it.
    if (session.needsWelcome) sendWelcome(ctx, session);
    const { rect, offscreen } = updateInterest(ctx, session);
    const mine = eventsFor(sim, events, rect, session.id).map((e) => compactEvent(e, session.id));
    if (mine.length > 0) session.client.send(ServerMessage.events, mine);
    const team = sim.character(session.id)?.team ?? 0;
    if (due.directions) session.client.send(ServerMessage.directions, directionsFor(offscreen, team));
    if (minimap) session.client.send(ServerMessage.minimap, minimap[team]);
  }
}

/** Bytes sent so far to each connected session (patches + messages), by session id. */
export function sentBytesBySession(sessions: ReadonlyMap<string, Session>): Map<string, number> {
  const out = new Map<string, number>();
  for (const [id, s] of sessions) if (s.connected) out.set(id, s.sent.patch + s.sent.message);
  return out;
}

/** Bytes sent so far to connected sessions, summed by kind (state patches vs messages). */
export function sentBytesByKind(sessions: Iterable<Session>): { patch: number; message: number } {
  const out = { patch: 0, message: 0 };
  for (const s of sessions) {
    if (!s.connected) continue;
    out.patch += s.sent.patch;
    out.message += s.sent.message;
  }
  return out;
}
