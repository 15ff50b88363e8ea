import { type Client, CloseCode, type Room } from '@colyseus/core';
import {
  ClientMessage,
  ClientMessageSchemas,
  clampViewArea,
  ServerMessage,
  type Simulation,
  validateWith,
} from '@decla-red/game-core';
import type { GameMetrics } from '../http/metrics.js';
import type { Session } from './session.js';

/** Client message types the room accepts. */
export type InboxType = keyof typeof ClientMessageSchemas;

/** What the inbox needs from its room. */
export interface InboxContext {
  sim: Simulation;
  metrics: GameMetrics;
}

/**
 * Takes one client message: validates it by its declared schema, then applies it within its
 * budget (input frames to the session's input stream, view size to the session, bounded by the fair view; frame-rate
 * reports to the metrics). Over-budget valid messages are counted in
 * `decla_throttled_messages_total` and never strike; the newest is applied when the budget refills
 * (`session.limits.flush`, each tick). Returns why an invalid message was refused (a strike), else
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
  const apply = validated(ctx, session, type, message);
  if (typeof apply === 'string') return apply;
  if (!session.limits.offer(type, now, apply)) ctx.metrics.throttledMessages.inc({ type });
  return null;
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

/** The message's effect as a closure, or why it is invalid. */
function validated(
  ctx: InboxContext,
  session: Session,
  type: InboxType,
  message: unknown,
): (() => void) | string {
  if (type === 'input') {
    const input = validateWith(ClientMessageSchemas.input, message);
    if (!input.ok) return input.error;
    const { frames } = input.value;
    // Applied at its input step (input-steps.ts); here it only joins the stream.
    return () => void session.inputs.offer(frames);
  }
  if (type === 'view') {
    const view = validateWith(ClientMessageSchemas.view, message);
    if (!view.ok) return view.error;
    // Bounded once here, so asking for a larger view than the fair one never widens the interest.
    const bounded = clampViewArea({ x: 0, y: 0, ...view.value });
    return () => {
      session.interest.width = bounded.width;
      session.interest.height = bounded.height;
    };
  }
  const stats = validateWith(ClientMessageSchemas.clientStats, message);
  if (!stats.ok) return stats.error;
  const { fps, distanceScale, lightsScale, ping } = stats.value;
  return () => {
    if (ping !== undefined) session.ping = Math.round(ping);
    ctx.metrics.clientFps.observe(fps);
    ctx.metrics.clientDistanceScale.observe(distanceScale);
    ctx.metrics.clientLightsScale.observe(lightsScale);
  };
}

/**
 * Registers the room's message handlers: each known type is validated and applied ({@link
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
