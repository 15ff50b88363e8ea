import { Client, type Room } from '@colyseus/sdk';
import {
  ClientMessage,
  type DirectionsMessage,
  GameState,
  type InputFrame,
  type JoinOptions,
  type MinimapMessage,
  ROOM_NAME,
  type SimEvent,
  SnapshotBuffer,
  type World,
} from '@decla-red/game-core';
import { emptyFrame, type FrameState } from '../frame/frame.js';
import { buildFrame } from '../frame/frame-builder.js';
import { RemoteProjectiles } from '../mirror/remote-projectiles.js';
import { characterSample, publishPatch, STEP_KEYS } from '../mirror/state-reader.js';
import { WorldModel } from '../mirror/world-model.js';
import { CoreStepper } from '../prediction/core-stepper.js';
import { Predictor } from '../prediction/predictor.js';
import { ShotPredictor } from '../prediction/shot-predictor.js';
import type { GameStore } from '../store/game-store.js';
import { leaveMessage } from './leave-message.js';
import { InputPacer, ViewDebouncer } from './pacing.js';
import { listenToRoom, type MessageTarget } from './room-listeners.js';

/** Aim drawn before the first prediction. */
const DEFAULT_AIM = { x: 1, y: 0 } as const;

/** Receives game events (sound, vibration, pop-ups). */
export type EventListener = (events: readonly SimEvent[], selfId: string) => void;

/**
 * One joined room: Colyseus connection, automatic reconnection, snapshot buffer for remote
 * characters, other players' projectiles flown with game-core's rules (remote-projectiles.ts),
 * prediction for the own character and its shots, and the store updates the HUD reads (through
 * state-reader.ts; the messages' handlers are in room-listeners.ts). Rendering code calls
 * {@link update} once per animation frame and draws {@link frame}.
 */
export class GameSession implements MessageTarget {
  readonly buffer = new SnapshotBuffer({ stepKeys: STEP_KEYS });
  readonly world = new WorldModel();
  readonly frame: FrameState = emptyFrame();
  selfId: string;
  team = 0;
  /** Smoothed round trip, ms (starts at a typical value until the first ping). */
  rtt = 100;
  predictor: Predictor | null = null;
  /** Own shots, predicted and matched to the server's (shot-predictor.ts). */
  readonly shots = new ShotPredictor();
  /** Other players' projectiles, flown between the server's refreshes (null before the world). */
  remote: RemoteProjectiles | null = null;
  private stepperKey = '';
  private readonly eventListeners = new Set<EventListener>();
  directions: DirectionsMessage = { allies: [], enemies: [] };
  private lastFrame = Number.NaN;
  private timers: ReturnType<typeof setInterval>[] = [];
  private readonly inputPacer = new InputPacer();
  private readonly viewDebouncer = new ViewDebouncer();
  private leaving = false;
  private pinged = false;
  /** Latest minimap payload (planet owners, allies), or null before the first. */
  minimap: MinimapMessage | null = null;
  /** Who killed the own character, until it respawns (kill cam). */
  killerId: string | null = null;

  private constructor(
    readonly room: Room<unknown, GameState>,
    private readonly store: GameStore,
  ) {
    this.selfId = room.sessionId;
    room.reconnection.minUptime = 1000;
    room.reconnection.maxRetries = 8;
    room.reconnection.maxDelay = 3000;
    room.onStateChange((state) => this.onPatch(state));
    listenToRoom(room, store, this);
    room.onLeave((code) => this.onLeave(code));
    this.timers.push(setInterval(() => this.measureRtt(), 2000));
    this.measureRtt();
    store.getState().connected();
  }

  /**
   * Joins a room (by id) or the best one (`null`: join or create; with `openPrivate`, a new private
   * room) and switches to the game.
   */
  static async join(
    serverUrl: string,
    name: string,
    roomId: string | null,
    store: GameStore,
    openPrivate = false,
  ): Promise<GameSession> {
    store.getState().joining();
    try {
      const client = new Client(serverUrl);
      // `private` + joinOrCreate: the server opens a hidden room for this player (friends use its code).
      const options: JoinOptions = openPrivate ? { playerName: name, private: true } : { playerName: name };
      const room = roomId
        ? await client.joinById<GameState>(roomId, options, GameState)
        : await client.joinOrCreate<GameState>(ROOM_NAME, options, GameState);
      return new GameSession(room, store);
    } catch (error) {
      store
        .getState()
        .joinFailed(`Could not join: ${error instanceof Error ? error.message : String(error)}`);
      throw error;
    }
  }

  emit(events: readonly SimEvent[]): void {
    for (const listener of this.eventListeners) listener(events, this.selfId);
  }

  reconnected(): void {
    this.buffer.clear();
    this.remote?.clear();
    this.predictor?.stop();
    this.shots.clear();
    this.viewDebouncer.reset();
    this.inputPacer.reset();
  }

  /** Subscribes to game events; returns the unsubscribe function. */
  onEvents(listener: EventListener): () => void {
    this.eventListeners.add(listener);
    return () => this.eventListeners.delete(listener);
  }

  /** Leaves on purpose (settings → leave). */
  leave(): void {
    this.leaving = true;
    void this.room.leave(true);
    this.dispose();
    this.store.getState().left(null);
  }

  /**
   * Tells the server how much world the window shows (it bounds it to the fair view). Call every
   * frame: the first size goes out at once, later ones once a resize has settled (pacing.ts).
   */
  sendView(width: number, height: number, now = performance.now()): void {
    const size = this.viewDebouncer.offer(now, width, height);
    if (size) this.room.send(ClientMessage.view, size);
  }

  /** Frame-rate report for the server's metrics. */
  sendStats(fps: number, distanceScale: number, lightsScale: number): void {
    const clamp = (v: number, max: number) => Math.min(max, Math.max(0, Number.isFinite(v) ? v : 0));
    this.room.send(ClientMessage.clientStats, {
      fps: clamp(fps, 1000),
      distanceScale: clamp(distanceScale, 4),
      lightsScale: clamp(lightsScale, 4),
      ping: clamp(Math.round(this.rtt), 10_000),
    });
  }

  /**
   * Advances prediction, sends input (one frame per 25 ms input step whatever the frame rate, each
   * message repeating the two frames before; pacing.ts), rebuilds {@link frame}.
   */
  update(now: number, input: InputFrame, viewWidth: number, viewHeight: number): FrameState {
    // Shots are predicted: the private simulation fires them (energy, interval) and they are sent
    // by id; `shoot` stays false so the server fires only those. A press (`shot`, latched by the
    // controls) fires once in the private simulation even if the button is up again.
    const predictor = this.predictor;
    const active = predictor?.active === true;
    predictor?.advance(now, {
      ...input,
      shoot: input.shoot && active,
      shot: active ? input.shot : undefined,
    });
    // The tick the remote characters are drawn at: the server tests our shots against that moment.
    const viewTick = this.buffer.tickAt(now);
    this.remote?.advance(viewTick, Number.isNaN(this.lastFrame) ? 0 : now - this.lastFrame);
    this.lastFrame = now;
    const stepper = predictor?.stepper as CoreStepper | undefined;
    const fired = this.shots.step(now, stepper, this.selfId, this.team, this.rtt, predictor ?? undefined);
    for (const e of fired) if (e.shotId !== undefined) this.inputPacer.fire(e.shotId, viewTick);
    if (fired.length > 0) this.emit(fired);
    const message = this.inputPacer.offer(now, { ...input, shoot: false }, viewTick);
    if (message) this.room.send(ClientMessage.input, message);
    // The drawn aim is the predicted character's: the last non-zero aim of the controls.
    const aim = stepper?.aim ?? DEFAULT_AIM;
    return buildFrame(this, now, viewWidth, viewHeight, this.directions, aim);
  }

  private onPatch(state: GameState): void {
    const now = performance.now();
    const remote = new Map<string, Record<string, number>>();
    let self: (typeof state.characters extends { get(k: string): infer V } ? V : never) | undefined;
    state.characters.forEach((c, id) => {
      if (id === this.selfId) self = c;
      else remote.set(`c:${id}`, characterSample(c));
    });
    this.buffer.push(now, remote, state.tick);
    const round = state.round;
    const key = `${round.seed}:${round.worldSize}:${this.team}`;
    if (key !== this.stepperKey && round.seed !== 0) {
      this.stepperKey = key;
      const team = this.team === 1 ? 1 : 0;
      const stepper = new CoreStepper(round.seed, round.worldSize, team);
      this.predictor = new Predictor(stepper);
      this.remote = new RemoteProjectiles(stepper.world);
      this.shots.clear();
    }
    this.remote?.onPatch(state.tick, state.projectiles.entries());
    const stepper = this.predictor?.active ? (this.predictor.stepper as CoreStepper) : undefined;
    this.shots.onPatch(now, state.tick, stepper, state.projectiles, state.self.get(this.selfId), this.rtt);
    this.world.update(state.planets.values(), state.lamps.values());
    if (self && this.predictor) {
      if (self.alive) this.predictor.reconcile(now, self, this.rtt);
      else this.predictor.stop();
    }
    publishPatch(this.store, state, self, this.selfId, this.team, this.killerId);
  }

  /** This round's world as the client generates it from the seed, or null before the first patch. */
  roundWorld(): World | null {
    const round = this.room.state?.round;
    return round && round.seed !== 0 ? CoreStepper.worldFor(round.seed, round.worldSize) : null;
  }

  /** Own character's last authoritative state (for the camera while dead). */
  serverSelf() {
    return this.room.state?.characters?.get(this.selfId);
  }

  private measureRtt(): void {
    this.room.ping((ms) => {
      if (!Number.isFinite(ms) || ms < 0) return;
      this.rtt = this.pinged ? this.rtt * 0.7 + ms * 0.3 : ms;
      this.pinged = true;
      this.store.getState().netMeasured({ ping: Math.round(this.rtt) });
    });
  }

  private onLeave(code: number): void {
    this.dispose();
    if (this.leaving) return;
    const store = this.store.getState();
    store.left(leaveMessage(code));
  }

  private dispose(): void {
    for (const timer of this.timers) clearInterval(timer);
    this.timers = [];
    this.eventListeners.clear();
  }
}
