import { type Client, ErrorCode, Room, type RoomException, ServerError } from '@colyseus/core';
import {
  createSimulation,
  GameState,
  SelfState,
  ServerMessage,
  type ShutdownMessage,
  type SimEvent,
  type Simulation,
  type ViewRect,
  validateJoinOptions,
} from '@decla-red/game-core';
import {
  type GameRoomOptions,
  type ResolvedRoomOptions,
  resolveRoomOptions,
} from '../config/room-options.js';
import { serverLogger } from '../lifecycle/logger.js';
import { gameMetrics } from '../metrics/metrics.js';
import { phasedPatchTimer } from './cadence.js';
import {
  type ClientsContext,
  patchClients,
  sentBytesByKind,
  sentBytesBySession,
  updateInterest,
  viewRectOf,
} from './clients.js';
import { FaultLog } from './faults.js';
import { drain, type InboxContext, listenToClients } from './inbox.js';
import { RoomListing } from './listing.js';
import type { RoomMetadata } from './metadata.js';
import { keepsSeat, markAway, markBack } from './presence.js';
import { MAX_MESSAGES_PER_SECOND } from './rate-limit.js';
import { serverSideOptions } from './server-options.js';
import { Session } from './session.js';
import { SimClock } from './sim-clock.js';
import { StateSync } from './state-sync.js';

/**
 * The decla.red room: thin glue between Colyseus and the game-core {@link Simulation}. The
 * simulation runs on fixed steps (its own accumulator); the schema is synced and each client's
 * StateView updated at the patch rate; messages are checked by their schemas and held to per-type
 * budgets, with decaying strikes for invalid ones (inbox.ts, rate-limit.ts), queued on their
 * session and applied by the tick before the simulation steps.
 *
 * @example
 * ```ts
 * import { defineServer, defineRoom } from '@colyseus/core';
 * import { GameRoom } from '@decla-red/server';
 * const server = defineServer({ rooms: { 'decla.red': defineRoom(GameRoom, { botCount: 8 }) } });
 * ```
 */
export class GameRoom extends Room<{ state: GameState; metadata: RoomMetadata }> {
  override state = new GameState();
  /** The simulation this room runs (read it in tests and tools, do not mutate). */
  sim!: Simulation;
  /** Resolved options of this room. */
  config!: ResolvedRoomOptions;
  /** Timing of the fixed steps (for metrics and the benchmark). */
  readonly stepClock = new SimClock();
  private sync!: StateSync;
  /** What the per-client patch work reads (clients.ts). */
  private ctx!: ClientsContext;
  private inbox!: InboxContext;
  private readonly sessions = new Map<string, Session>();
  private pending: SimEvent[] = [];
  private patches = 0;
  private readonly metrics = gameMetrics();
  // Redis may be away; the listing is re-registered when it is back (see lifecycle/redis.ts).
  private readonly listing = new RoomListing(this.metrics, (next) =>
    this.setMetadata(next).catch((error: unknown) => this.faults.report('setMetadata', error)),
  );
  /** Opened privately (unlisted; room-limit.ts sets it before onCreate), told in `welcome`. */
  protected privateRoom = false;
  private patchPhase: NodeJS.Timeout | undefined;
  private log = serverLogger();
  private faults = new FaultLog(this.log);

  /** What {@link onBeforeShutdown} tells players; the CLI sets it from `--drain-seconds`. */
  static shutdownNotice: ShutdownMessage = { reason: 'server restarting', drainSeconds: 10 };

  override onCreate(options: GameRoomOptions): void {
    // Only the host's options: Colyseus merges the client's join options into `options`.
    this.config = resolveRoomOptions(serverSideOptions(this.roomName, options));
    this.log = serverLogger().child({ roomId: this.roomId });
    this.faults = new FaultLog(this.log);
    const { seed, worldSize, scoreLimit, botCount, physicsRate, patchRate } = this.config;
    this.maxClients = this.config.playerLimit;
    this.patchRate = null;
    this.patchPhase = phasedPatchTimer(
      this.roomId,
      patchRate,
      (ms) => {
        this.patchRate = ms;
      },
      (error) => this.faults.report('patch timer', error),
    );
    this.maxMessagesPerSecond = MAX_MESSAGES_PER_SECOND;
    this.sim = createSimulation({ seed, worldSize, scoreLimit, botCount, stepHz: physicsRate });
    this.sync = new StateSync(this.state, this.sim);
    this.ctx = { sim: this.sim, state: this.state, config: this.config, privateRoom: this.privateRoom };
    this.sync.sync();
    this.metrics.rooms.inc();
    this.refreshMetadata();
    // The timer only decides how many fixed steps are due; never less often than the patch rate.
    const tickMs = Math.min(1000 / 60, 1000 / patchRate);
    this.setSimulationInterval((deltaMs) => this.tick(deltaMs), tickMs);
    // Every message type, and any unknown one, goes through the inbox's checks (inbox.ts).
    this.inbox = { sim: this.sim, metrics: this.metrics };
    listenToClients(this, this.inbox, this.sessions);
  }

  override onJoin(client: Client, options: unknown): void {
    const join = validateJoinOptions(options);
    if (!join.ok) {
      this.log.info({ sessionId: client.sessionId, reason: join.error }, 'join refused');
      throw new ServerError(ErrorCode.APPLICATION_ERROR, `decla.red: ${join.error}`);
    }
    this.sim.joinHuman(client.sessionId, join.value.playerName);
    this.state.self.set(client.sessionId, new SelfState());
    const session = new Session(client.sessionId, client, (kind, bytes) =>
      this.metrics.sentBytes.inc({ kind }, bytes),
    );
    this.sessions.set(client.sessionId, session);
    this.metrics.clients.inc();
    this.sync.sync();
    updateInterest(this.ctx, session);
    this.refreshMetadata();
    this.log.info({ sessionId: client.sessionId, name: join.value.playerName }, 'player joined');
  }

  override onDrop(client: Client, code?: number): void {
    const session = this.sessions.get(client.sessionId);
    if (!session) return;
    markAway(this.sim, this.state, session);
    this.metrics.clients.dec();
    this.log.info({ sessionId: client.sessionId, code }, 'player dropped');
    this.refreshMetadata();
    // Dropped for abuse, or the server is going away: no seat kept for a comeback (presence.ts).
    if (!keepsSeat(code) || this.config.reconnectSeconds <= 0) return;
    // Rejects when the window ends or the room is disposing; either way the seat is simply gone.
    this.allowReconnection(client, this.config.reconnectSeconds).catch(() => {});
  }

  override onReconnect(client: Client): void {
    const session = this.sessions.get(client.sessionId);
    if (!session) return;
    markBack(this.state, session, client);
    this.metrics.clients.inc();
    this.refreshMetadata();
    updateInterest(this.ctx, session);
  }

  override onLeave(client: Client): void {
    const session = this.sessions.get(client.sessionId);
    if (!session) return;
    if (session.connected) this.metrics.clients.dec();
    session.interest.dispose();
    this.sessions.delete(client.sessionId);
    this.sim.leaveHuman(client.sessionId);
    this.sync.sync();
    this.refreshMetadata();
    this.log.info({ sessionId: client.sessionId }, 'player left');
  }

  /** Graceful shutdown: tell every player why before Colyseus closes the room with 4001. */
  override onBeforeShutdown(): void {
    for (const session of this.sessions.values()) {
      if (session.connected) session.client.send(ServerMessage.shutdown, GameRoom.shutdownNotice);
    }
    super.onBeforeShutdown();
  }

  override onDispose(): void {
    clearTimeout(this.patchPhase);
    // onCreate refused (bad options or the room limit): nothing was counted.
    if (!this.sim) return;
    this.metrics.rooms.dec();
    this.listing.release();
    for (const session of this.sessions.values()) {
      if (session.connected) this.metrics.clients.dec();
      session.interest.dispose();
    }
    this.sessions.clear();
  }

  override onUncaughtException(error: RoomException, methodName: string): void {
    // Keep the room alive whatever a handler threw; the error is logged, never rethrown.
    // Refused joins (ServerError) are the client's problem, not the server's.
    if (error.cause instanceof ServerError) return;
    this.faults.report(methodName, error.cause ?? error);
  }

  /** Colyseus' patch timer is not guarded: a throwing patch must not reach the process. */
  override broadcastPatch(): boolean {
    try {
      return super.broadcastPatch();
    } catch (error) {
      this.faults.report('onBeforePatch', error);
      return false;
    }
  }

  /**
   * The fixed tick: drain every session's validated messages (inbox.ts), run the steps due after
   * `deltaMs` (`sim.advance`), keep their events for the patch. Paused while nobody is connected.
   */
  private tick(deltaMs: number): void {
    if (this.sessions.size === 0) return; // nothing accumulates: the world resumes where it stopped
    const now = Date.now();
    for (const session of this.sessions.values()) if (session.connected) drain(this.inbox, session, now);
    const replaced = this.sim.rewindsReplaced;
    const events = this.stepClock.run(this.sim, deltaMs, this.metrics);
    if (this.sim.rewindsReplaced > replaced)
      this.metrics.rewindClamped.inc(this.sim.rewindsReplaced - replaced);
    for (const event of events) this.pending.push(event);
  }

  /** Patch-rate work: mirror the simulation, then each client's view, events and messages (clients.ts). */
  override onBeforePatch(): void {
    const screens: ViewRect[] = [];
    for (const s of this.sessions.values()) if (s.connected) screens.push(this.viewRectOf(s));
    this.sync.sync(screens);
    this.state.tickLoad = this.stepClock.loadPercent;
    this.state.tick = this.sim.tick;
    const events = this.pending;
    this.pending = [];
    patchClients(this.ctx, this.sessions.values(), events, this.patches++);
    this.refreshMetadata();
  }

  /** Bytes sent so far to each connected client (patches + messages), for tools and the benchmark. */
  sentBytesPerClient(): number[] {
    return [...this.sentBytesBySession().values()];
  }

  /** Bytes sent so far to each connected client by session id (per-client percentiles in tools). */
  sentBytesBySession(): Map<string, number> {
    return sentBytesBySession(this.sessions);
  }

  /** Bytes sent so far to connected clients, summed by kind (state patches vs messages). */
  sentBytesByKind(): { patch: number; message: number } {
    return sentBytesByKind(this.sessions.values());
  }

  /** The client's view rectangle: its bounded size around its own character (or its killer's). */
  viewRectOf(session: Session): ViewRect {
    return viewRectOf(this.sim, session);
  }

  /** Persists the lobby listing when something shown there changed (listing.ts). */
  private refreshMetadata(): void {
    let away = 0;
    for (const s of this.sessions.values()) if (!s.connected) away++;
    this.listing.refresh(this.sim, this.config.name, this.config.scoreLimit, away);
  }
}
