import type { Client } from '@colyseus/core';
import { Decoder, Encoder } from '@colyseus/schema';
import {
  createSimulation,
  GameState,
  SelfState,
  type SimEvent,
  type Simulation,
  type ViewRect,
  type World,
} from '@decla-red/game-core';
import { gameMetrics } from '../src/metrics/metrics.js';
import { type ClientsContext, patchClients, updateInterest, viewRectOf } from '../src/room/clients.js';
import { drain, receive } from '../src/room/inbox.js';
import { Session } from '../src/room/session.js';
import { StateSync } from '../src/room/state-sync.js';

/** One client of the pipeline: its decoded copy of the state and the events it was sent. */
export interface PipelineClient {
  readonly id: string;
  readonly state: GameState;
  readonly events: SimEvent[];
}

/**
 * GameRoom's own pipeline on a simulated clock, without sockets or timers: messages go through the
 * inbox (validation, budgets, the session's queue), each tick drains the queues into the
 * simulation's input queues (applied at their input step), and each patch runs StateSync, the clients' StateViews and
 * fan-out (clients.ts) and is encoded per view by Colyseus' encoder and decoded into each client's
 * own GameState, as a client would see it. Deterministic for a given sequence of calls.
 */
export class RoomPipeline {
  readonly sim: Simulation;
  readonly state = new GameState();
  /** Simulated wall time, ms. */
  now = 0;
  private readonly sessions = new Map<string, Session>();
  private readonly clients = new Map<string, PipelineClient & { decoder: Decoder }>();
  private readonly sync: StateSync;
  private readonly encoder: Encoder;
  private readonly ctx: ClientsContext;
  private readonly inbox = { metrics: gameMetrics() } as const;
  private pending: SimEvent[] = [];
  private patches = 0;

  constructor(world: World, options: { maxRewindMs?: number } = {}) {
    this.sim = createSimulation({ seed: 1, botCount: 0, scoreLimit: 1e9, ...options });
    this.sim.setWorld(world);
    this.sync = new StateSync(this.state, this.sim);
    this.sync.sync();
    this.encoder = new Encoder(this.state);
    const config = { physicsRate: 200, patchRate: 20 };
    this.ctx = { sim: this.sim, state: this.state, config, privateRoom: false };
  }

  /** A player joins (teams alternate, as `joinHuman` balances them). */
  join(id: string): PipelineClient {
    this.sim.joinHuman(id, id);
    this.state.self.set(id, new SelfState());
    const client = new ClientStandIn(id, (events) => this.clients.get(id)?.events.push(...events));
    const session = new Session(id, client as unknown as Client, () => {});
    this.sessions.set(id, session);
    this.sync.sync();
    updateInterest(this.ctx, session);
    const state = new GameState();
    const record = { id, state, events: [] as SimEvent[], decoder: new Decoder(state) };
    this.clients.set(id, record);
    return record;
  }

  /** A client message arrives now; fails the test if the inbox refuses it. */
  receive(id: string, type: 'input', message: unknown): void {
    const session = this.sessions.get(id);
    if (!session) throw new Error(`no session ${id}`);
    const problem = receive({ sim: this.sim, ...this.inbox }, session, type, message, this.now);
    if (problem !== null) throw new Error(`inbox refused ${type}: ${problem}`);
  }

  /** One millisecond of room time, as GameRoom's tick: drain the queued messages, step what is due. */
  tick(): void {
    this.now += 1;
    for (const session of this.sessions.values()) drain({ sim: this.sim, ...this.inbox }, session, this.now);
    for (const event of this.sim.advance(1)) this.pending.push(event);
  }

  /** A patch as GameRoom.onBeforePatch and Colyseus' SchemaSerializer make it, decoded per client. */
  patch(): void {
    const screens: ViewRect[] = [...this.sessions.values()].map((s) => viewRectOf(this.sim, s));
    this.sync.sync(screens);
    this.state.tick = this.sim.tick;
    const events = this.pending;
    this.pending = [];
    patchClients(this.ctx, this.sessions.values(), events, this.patches++);
    const it = { offset: 1 };
    this.encoder.encode(it);
    const shared = it.offset;
    for (const [id, client] of this.clients) {
      const view = this.sessions.get(id)?.interest.view;
      if (!view) continue;
      const bytes = this.encoder.encodeView(view, shared, it);
      client.decoder.decode(bytes, { offset: 1 });
    }
    this.encoder.discardChanges();
  }
}

/** What a Session needs of a Colyseus client: the events it is sent are handed to `onEvents`. */
class ClientStandIn {
  view: unknown;
  constructor(
    readonly sessionId: string,
    private readonly onEvents: (events: SimEvent[]) => void,
  ) {}
  raw(): void {}
  send(type: string, payload: unknown): void {
    if (type === 'events') this.onEvents(payload as SimEvent[]);
  }
  leave(): void {}
}
