import { type Client, CloseCode, ErrorCode, Room, type RoomException, ServerError } from '@colyseus/core';
import { Encoder } from '@colyseus/schema';
import {
  ClientMessage,
  clampViewArea,
  createSimulation,
  GameState,
  SelfState,
  ServerMessage,
  type ShutdownMessage,
  type SimEvent,
  type Simulation,
  type ViewRect,
  validateJoinOptions,
  viewFocus,
  type WelcomeMessage,
} from '@decla-red/game-core';
import {
  type GameRoomOptions,
  type ResolvedRoomOptions,
  resolveRoomOptions,
} from '../config/room-options.js';
import { gameMetrics } from '../http/metrics.js';
import { serverLogger } from '../lifecycle/logger.js';
import { duePatchMessages, phaseOf } from './cadence.js';
import { compactEvent, directionsFor, eventsFor } from './fanout.js';
import { FaultLog } from './faults.js';
import { type InboxType, receive, strike } from './inbox.js';
import { applyInputSteps } from './input-steps.js';
import { metadataChanged, type RoomMetadata, roomMetadata } from './metadata.js';
import { minimapFor } from './minimap.js';
import { MAX_MESSAGES_PER_SECOND } from './rate-limit.js';
import { serverSideOptions } from './server-options.js';
import { Session } from './session.js';
import { SimClock } from './sim-clock.js';
import { StateSync } from './state-sync.js';
import { visibleEntities } from './visibility.js';

/**
 * Close codes after which a dropped client gets no reconnection window: 4002 is how Colyseus and
 * this room drop floods and invalid frames; 4001 is a server shutdown (the room is going away). (An oversized frame shows up as 1006, like a network
 * loss, so it keeps its window; it can do nothing with it but come back politely.)
 */
const NO_RECONNECT_CODES = new Set<number>([CloseCode.WITH_ERROR, CloseCode.SERVER_SHUTDOWN]);

// A 256-player room's first full state (every PlayerInfo) outgrows schema's 8 KB default encode
// buffer; raise it once (only ever upwards, so a host's own larger setting stays).
Encoder.BUFFER_SIZE = Math.max(Encoder.BUFFER_SIZE, 64 * 1024);

/**
 * The decla.red room: thin glue between Colyseus and the game-core {@link Simulation}. The
 * simulation runs on fixed steps (its own accumulator); the schema is synced and each client's
 * StateView updated at the patch rate; messages are checked by their schemas and held to per-type
 * budgets, with decaying strikes for invalid ones (inbox.ts, rate-limit.ts), before they reach the
 * simulation.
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
  private readonly sessions = new Map<string, Session>();
  private pending: SimEvent[] = [];
  private patches = 0;
  private readonly metrics = gameMetrics();
  private lastMetadata: RoomMetadata | undefined;
  private lastBots = 0;
  /** Opened privately (unlisted; set by room-limit.ts before the first join), told in `welcome`. */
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
    // Rooms created together would otherwise encode their patches in the same instant: start each
    // room's patch timer at its own phase so one process's patches spread over the interval.
    const patchMs = 1000 / patchRate;
    this.patchRate = null;
    this.patchPhase = setTimeout(
      () => {
        try {
          this.patchRate = patchMs;
        } catch (error) {
          this.faults.report('patch timer', error);
        }
      },
      phaseOf(this.roomId, patchMs),
    );
    this.maxMessagesPerSecond = MAX_MESSAGES_PER_SECOND;
    this.sim = createSimulation({ seed, worldSize, scoreLimit, botCount, stepHz: physicsRate });
    applyInputSteps(this.sim, this.sessions);
    this.sync = new StateSync(this.state, this.sim);
    this.sync.sync();
    this.metrics.rooms.inc();
    this.refreshMetadata();
    // The timer only decides how many fixed steps are due; never less often than the patch rate.
    const tickMs = Math.min(1000 / 60, 1000 / patchRate);
    this.setSimulationInterval((deltaMs) => this.tick(deltaMs), tickMs);
    this.onMessage(ClientMessage.input, (client, message) => this.handle(client, 'input', message));
    this.onMessage(ClientMessage.view, (client, message) => this.handle(client, 'view', message));
    this.onMessage(ClientMessage.clientStats, (client, message) =>
      this.handle(client, 'clientStats', message),
    );
    this.onMessage('*', (client, type) => this.reject(client, String(type), 'unknown message type'));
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
    this.updateInterest(session);
    this.refreshMetadata();
    this.log.info({ sessionId: client.sessionId, name: join.value.playerName }, 'player joined');
  }

  override onDrop(client: Client, code?: number): void {
    const session = this.sessions.get(client.sessionId);
    if (!session) return;
    session.connected = false;
    this.metrics.clients.dec();
    // Stand still while away; the character stays in the world and keeps team and score.
    session.inputs.clear();
    this.sim.setInput(session.id, { move: { x: 0, y: 0 }, aim: { x: 0, y: 0 }, shoot: false });
    const player = this.state.players.get(session.id);
    if (player) player.connected = false;
    this.log.info({ sessionId: client.sessionId, code }, 'player dropped');
    // Dropped for abuse, or the server is going away: no seat kept for a comeback.
    if (code !== undefined && NO_RECONNECT_CODES.has(code)) return;
    if (this.config.reconnectSeconds > 0) {
      // Rejects when the window ends or the room is disposing; either way the seat is simply gone.
      this.allowReconnection(client, this.config.reconnectSeconds).catch(() => {});
    }
  }

  override onReconnect(client: Client): void {
    const session = this.sessions.get(client.sessionId);
    if (!session) return;
    session.bind(client);
    this.metrics.clients.inc();
    const player = this.state.players.get(session.id);
    if (player) player.connected = true;
    this.updateInterest(session);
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
    this.metrics.bots.dec(this.lastBots);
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

  /** Runs the fixed steps due after `deltaMs` of wall time. Paused while nobody is connected. */
  private tick(deltaMs: number): void {
    // Nothing accumulates while paused: the world resumes where it stopped.
    if (this.sessions.size === 0) return;
    const now = Date.now();
    for (const session of this.sessions.values()) if (session.connected) session.limits.flush(now);
    const events = this.stepClock.run(this.sim, deltaMs, this.metrics);
    for (const event of events) this.pending.push(event);
  }

  /** Patch-rate work: mirror the simulation, move each view, fan out events and directions. */
  override onBeforePatch(): void {
    const screens: ViewRect[] = [];
    for (const s of this.sessions.values()) if (s.connected) screens.push(this.viewRectOf(s));
    this.sync.sync(screens);
    this.state.tickLoad = this.stepClock.loadPercent;
    this.state.tick = this.sim.tick;
    const events = this.pending;
    this.pending = [];
    // Arrows and minimap at their own rates (room/cadence.ts).
    const due = duePatchMessages(this.patches++, this.config.patchRate);
    const minimap = due.minimap ? minimapFor(this.sim) : null;
    for (const session of this.sessions.values()) {
      if (!session.connected) continue;
      const info = this.state.players.get(session.id);
      if (info && info.ping !== session.ping) info.ping = Math.min(65535, session.ping);
      // Sent with the first patch, not in onJoin, so a client's handlers registered right after
      // `joinOrCreate` resolves still see it.
      if (session.needsWelcome) this.welcome(session);
      const { rect, offscreen } = this.updateInterest(session);
      const mine = eventsFor(this.sim, events, rect, session.id).map(compactEvent);
      if (mine.length > 0) session.client.send(ServerMessage.events, mine);
      if (due.directions) {
        const team = this.sim.character(session.id)?.team ?? 0;
        session.client.send(ServerMessage.directions, directionsFor(offscreen, team));
      }
      if (minimap)
        session.client.send(ServerMessage.minimap, minimap[this.sim.character(session.id)?.team ?? 0]);
    }
    this.refreshMetadata();
  }

  /** Bytes sent so far to each connected client (patches + messages), for tools and the benchmark. */
  sentBytesPerClient(): number[] {
    return [...this.sentBytesBySession().values()];
  }

  /** Bytes sent so far to each connected client by session id (per-client percentiles in tools). */
  sentBytesBySession(): Map<string, number> {
    const out = new Map<string, number>();
    for (const [id, s] of this.sessions) if (s.connected) out.set(id, s.sent.patch + s.sent.message);
    return out;
  }

  /** Bytes sent so far to connected clients, summed by kind (state patches vs messages). */
  sentBytesByKind(): { patch: number; message: number } {
    const out = { patch: 0, message: 0 };
    for (const s of this.sessions.values()) {
      if (!s.connected) continue;
      out.patch += s.sent.patch;
      out.message += s.sent.message;
    }
    return out;
  }

  /** The client's view rectangle: its bounded size around its own character. */
  viewRectOf(session: Session): ViewRect {
    const focus = viewFocus(this.sim, session.id);
    return clampViewArea({
      x: focus?.x ?? 0,
      y: focus?.y ?? 0,
      width: session.interest.width,
      height: session.interest.height,
    });
  }

  private updateInterest(session: Session) {
    const rect = this.viewRectOf(session);
    const seen = this.sim.viewFor(rect);
    session.interest.update(visibleEntities(this.state, seen, session.id));
    return { rect, offscreen: seen.offscreen };
  }

  private welcome(session: Session): void {
    session.needsWelcome = false;
    const rect = this.viewRectOf(session);
    const message: WelcomeMessage = {
      characterId: session.id,
      team: this.sim.character(session.id)?.team ?? 0,
      viewWidth: rect.width,
      viewHeight: rect.height,
      physicsRate: this.config.physicsRate,
      patchRate: this.config.patchRate,
      privateRoom: this.privateRoom,
    };
    session.client.send(ServerMessage.welcome, message);
  }

  /** Validates and applies one client message (inbox.ts); anything wrong is a strike, never thrown. */
  private handle(client: Client, type: InboxType, message: unknown): void {
    const session = this.sessions.get(client.sessionId);
    if (!session) return;
    const problem = receive({ sim: this.sim, metrics: this.metrics }, session, type, message, Date.now());
    if (problem !== null) this.reject(client, type, problem);
  }

  /** An invalid message: a strike (inbox.ts), which closes the client with 4002 once they overflow. */
  private reject(client: Client, type: string, reason: string): void {
    const session = this.sessions.get(client.sessionId);
    strike({ sim: this.sim, metrics: this.metrics }, session, type, reason, Date.now());
  }

  /** Persists the lobby listing when something shown there changed. */
  private refreshMetadata(): void {
    const bots = this.sim.characters.filter((c) => c.isBot).length;
    this.metrics.bots.inc(bots - this.lastBots);
    this.lastBots = bots;
    const next = roomMetadata({
      name: this.config.name,
      bots,
      round: this.sim.round.number,
      phase: this.sim.round.phase,
      scores: this.sim.scores,
      scoreLimit: this.config.scoreLimit,
    });
    if (!metadataChanged(this.lastMetadata, next)) return;
    this.lastMetadata = next;
    // Redis may be away; the listing is re-registered when it is back (see lifecycle/redis.ts).
    this.setMetadata(next).catch((error: unknown) => this.faults.report('setMetadata', error));
  }
}
