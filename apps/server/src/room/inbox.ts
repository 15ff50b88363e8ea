import { type Client, CloseCode, type Room } from '@colyseus/core';
import {
  ClientMessage,
  type ClientMessageSchemas,
  type ClientPayload,
  clampViewArea,
  ServerMessage,
  type Simulation,
  validateClientMessage,
} from '@decla-red/game-core';
import type { GameMetrics } from '../metrics/metrics.js';
import type { Session } from './session.js';

/** Client message types the room accepts. */
export type InboxType = keyof typeof ClientMessageSchemas;

/** What the inbox needs from its room. */
export interface InboxContext {
  sim: Simulation;
  metrics: GameMetrics;
}

/*
 * A client message's whole way through the room, in this file: `onMessage` → {@link receive}
 * (schema, budget) → `session.queue` → the room's tick calls {@link drain}, which applies it
 * ({@link apply}) before the simulation steps.
 */

/**
 * Takes one client message: validates it by its declared schema and queues it on the session when
 * it fits its type's budget. Over-budget valid messages are counted in
 * `decla_throttled_messages_total` and never strike; the newest of each type is queued once the
 * budget refills ({@link drain}). Returns why an invalid message was refused (a strike), else
 * null. Never throws.
 */
export function receive(
  ctx: InboxContext,
  session: Session,
  type: InboxType,
  message: unknown,
  now: number,
): string | null {
  if (session.limits.closed) return null;
  const valid = validateClientMessage(type, message);
  if (!valid.ok) return valid.error;
  if (session.limits.admit(valid.value, now)) session.queue.push(valid.value);
  else ctx.metrics.throttledMessages.inc({ type });
  return null;
}

/**
 * Applies a session's queued messages, oldest first, with the deferred ones whose budget has
 * refilled by `now`, and bounds the player's shot rewinds by the server's own latency measurement
 * (latency-estimate.ts); the room's tick calls it before `sim.advance`.
 */
export function drain(ctx: InboxContext, session: Session, now: number): void {
  session.limits.release(now, session.queue);
  for (const message of session.queue) apply(ctx, session, message);
  session.queue.length = 0;
  ctx.sim.setRewindWindow(session.id, session.latency.window);
}

/**
 * A validated message's effect: input frames join the character's input queue in the simulation
 * (applied one per input step, `Simulation.queueInputs`); a view size, bounded by the fair view,
 * becomes the session's interest; a frame-rate report goes to the metrics.
 */
export function apply(ctx: InboxContext, session: Session, message: ClientPayload): void {
  switch (message.type) {
    case ClientMessage.input:
      ctx.sim.queueInputs(session.id, message.value.frames);
      return;
    case ClientMessage.view: {
      // Bounded here, so asking for a larger view than the fair one never widens the interest.
      const bounded = clampViewArea({ x: 0, y: 0, ...message.value });
      session.interest.width = bounded.width;
      session.interest.height = bounded.height;
      return;
    }
    case ClientMessage.clientStats: {
      const { fps, distanceScale, lightsScale, ping } = message.value;
      if (ping !== undefined) session.ping = Math.round(ping);
      ctx.metrics.clientFps.observe(fps);
      ctx.metrics.clientDistanceScale.observe(distanceScale);
      ctx.metrics.clientLightsScale.observe(lightsScale);
    }
  }
}

/**
 * Counts an invalid message as a strike: tells the client why (at most once a second) and closes
 * it with 4002 (no reconnection window) once the strikes overflow. Returns true when it closed.
 */
export function strike(
  ctx: InboxContext,
  session: Session | undefined,
  type: string,
  reason: string,
  now: number,
): boolean {
  if (session?.limits.closed) return false;
  ctx.metrics.rejectedMessages.inc({ reason: 'invalid' });
  if (!session?.connected) return false;
  const over = session.limits.strikes.add(now);
  if (now - session.lastRejectedAt >= 1000) {
    session.lastRejectedAt = now;
    session.client.send(ServerMessage.rejected, { type: type.slice(0, 40), reason: reason.slice(0, 200) });
  }
  if (!over) return false;
  session.limits.closed = true;
  ctx.metrics.kickedClients.inc({ reason: 'strikes' });
  session.client.leave(CloseCode.WITH_ERROR);
  return true;
}

/**
 * Registers the room's message handlers: each known type is validated and queued ({@link
 * receive}), anything invalid or of an unknown type is a strike ({@link strike}); never throws.
 */
export function listenToClients(
  room: Pick<Room, 'onMessage'>,
  ctx: InboxContext,
  sessions: ReadonlyMap<string, Session>,
): void {
  const reject = (client: Client, type: string, reason: string) =>
    strike(ctx, sessions.get(client.sessionId), type, reason, Date.now());
  const handle = (type: InboxType) => (client: Client, message: unknown) => {
    const session = sessions.get(client.sessionId);
    if (!session) return;
    const problem = receive(ctx, session, type, message, Date.now());
    if (problem !== null) reject(client, type, problem);
  };
  room.onMessage(ClientMessage.input, handle('input'));
  room.onMessage(ClientMessage.view, handle('view'));
  room.onMessage(ClientMessage.clientStats, handle('clientStats'));
  room.onMessage('*', (client, type) => reject(client, String(type), 'unknown message type'));
}
