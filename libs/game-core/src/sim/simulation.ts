import type { InputFrame } from '../protocol/messages.js';
import { MAX_REWIND_MS, POINT_INTERVAL, type Team } from '../rules/constants.js';
import { BOT_NAMES, createBrain } from './bots.js';
import { Character, type CharacterView } from './character.js';
import type { SimEvent } from './events.js';
import { PoseHistory } from './history.js';
import { applyInput, applyQueuedInputs } from './input.js';
import { type InputStream, ticksPerInput } from './input-stream.js';
import { type InterestView, type ViewCaps, type ViewRect, viewFor } from './interest.js';
import { Rng } from './prng.js';
import type { Projectile, ProjectileView } from './projectile.js';
import type { RewindWindow } from './rewind-window.js';
import { fillBots, joinHuman, leaveHuman, smallerTeam } from './roster.js';
import { type RoundState, resetRound, resolveOptions, type SimulationOptions } from './round.js';
import { spawnRoundStart } from './round-start.js';
import { spawnCharacter } from './spawn.js';
import { stepPlaying } from './step.js';
import { generateWorld, type World } from './world.js';

export type { RoundState, SimulationOptions } from './round.js';

/**
 * The deterministic decla.red simulation: same options and same input sequence (at the same
 * ticks) give bit-identical state. Colyseus-free; the server copies its state into the schema.
 */
export class Simulation {
  readonly options: Required<SimulationOptions>;
  readonly rng: Rng;
  world: World;
  readonly characters: Character[] = [];
  readonly byId = new Map<string, Character>();
  readonly projectiles: Projectile[] = [];
  /** Scores by team index. */
  readonly scores: [number, number] = [0, 0];
  readonly round: RoundState;
  /** Steps run so far. */
  tick = 0;
  nextProjectileId = 1;
  /** Seconds per step. */
  readonly dt: number;
  /** Most ticks a shot is rewound (`maxRewindMs`, {@link MAX_REWIND_MS} by default). */
  readonly maxRewindTicks: number;
  /** Claimed view ages replaced by their player's rewind window so far ({@link setRewindWindow}). */
  rewindsReplaced = 0;
  /** Where the characters were over the last {@link maxRewindTicks} (lag compensation). */
  readonly history: PoseHistory;
  private readonly stepNs: number;
  private accumulatorNs = 0;
  private readonly pointSteps: number;
  /** Physics steps per input step: queued frames are applied on every this-many-th step. */
  private readonly inputEvery: number;
  private botSerial = 0;
  /** False while the constructor adds the first bots, which the round start places. */
  private spawnOnAdd = true;
  private events: SimEvent[] = [];
  private counts: Int32Array;

  constructor(options: SimulationOptions = {}) {
    this.options = resolveOptions(options);
    this.rng = new Rng(this.options.seed);
    this.stepNs = Math.round(1e9 / this.options.stepHz);
    this.dt = this.stepNs / 1e9;
    this.maxRewindTicks = Math.round((this.options.maxRewindMs / 1000) * this.options.stepHz);
    this.history = new PoseHistory(this.maxRewindTicks + 2);
    this.pointSteps = Math.max(1, Math.round(POINT_INTERVAL / this.dt));
    this.inputEvery = ticksPerInput(this.options.stepHz);
    const worldSeed = this.rng.nextUint32();
    this.world = generateWorld(worldSeed, this.options.worldSize);
    this.counts = new Int32Array(this.world.planets.length * 2);
    this.round = { number: 1, phase: 'playing', winner: -1, endsIn: 0, seed: worldSeed };
    // The first round starts like every other: teams spread over their halves (sim/round-start.ts);
    // the bots are placed by that rule only, not first by the respawn rule as well.
    this.spawnOnAdd = false;
    fillBots(this);
    this.spawnOnAdd = true;
    spawnRoundStart(this);
  }

  /** Seconds simulated so far. */
  get time(): number {
    return this.tick * this.dt;
  }

  /** Adds a character and spawns it at once; `team` omitted = the smaller team. */
  addPlayer(id: string, name: string, team?: Team, isBot = false): CharacterView {
    if (this.byId.has(id)) throw new Error(`game-core: player "${id}" already exists; remove it first.`);
    const ch = new Character(id, name, team ?? smallerTeam(this), isBot);
    if (isBot) ch.bot = createBrain(this);
    this.characters.push(ch);
    this.byId.set(id, ch);
    if (this.spawnOnAdd) spawnCharacter(this, ch);
    return ch;
  }

  /**
   * Adds a bot named after a preset to `team` (default: the smaller team). Names carry no marker:
   * clients draw one from `isBot`, so it needs no emoji font and a human cannot fake it.
   */
  addBot(team?: Team): CharacterView {
    const n = this.botSerial++;
    const name = BOT_NAMES[n % BOT_NAMES.length] as string;
    return this.addPlayer(`bot-${n}`, name, team, true);
  }

  /** Removes a character (its projectiles keep flying). Returns whether it existed. */
  removePlayer(id: string): boolean {
    const ch = this.byId.get(id);
    if (ch === undefined) return false;
    this.byId.delete(id);
    this.characters.splice(this.characters.indexOf(ch), 1);
    return true;
  }

  /** A human joins the smaller team, replacing one of its bots; bots are then rebalanced. */
  joinHuman(id: string, name: string): CharacterView {
    return joinHuman(this, id, name);
  }

  /** A human leaves; bots refill up to the configured count. */
  leaveHuman(id: string): boolean {
    return leaveHuman(this, id);
  }

  /** Keeps max(0, botCount − humans) bots, adding to / removing from the teams to balance them. */
  fillBots(): void {
    fillBots(this);
  }

  /**
   * Sets a player's input now (kept until replaced), through {@link applyInput}: the client's
   * predictor and tools call it; the server queues frames instead ({@link queueInputs}). Unknown
   * ids and bots are ignored.
   */
  setInput(id: string, frame: InputFrame): void {
    const ch = this.byId.get(id);
    if (ch === undefined || ch.isBot) return;
    applyInput(ch, frame, this.tick, this.maxRewindTicks);
  }

  /**
   * Queues a player's input frames (an `input` message's, oldest first): de-duplicated by `seq`
   * and applied one per input step (every `ticksPerInput` steps) through {@link applyInput}, so
   * each lands on its own input step however the elapsed time is chunked; a player whose frame has
   * not arrived keeps its last input. Returns how many frames were new (0 for unknown ids and bots).
   */
  queueInputs(id: string, frames: readonly InputFrame[]): number {
    const ch = this.byId.get(id);
    if (ch === undefined || ch.isBot) return 0;
    return ch.inputs.offer(frames);
  }

  /**
   * Bounds a player's claimed view ages by the server's own latency measurement (null: only
   * `maxRewindMs`); a claim outside the window is replaced by its expected age and counted in
   * {@link rewindsReplaced}. Unknown ids are ignored.
   */
  setRewindWindow(id: string, window: RewindWindow | null): void {
    const ch = this.byId.get(id);
    if (ch !== undefined) ch.rewindWindow = window;
  }

  /** Forgets a player's queued frames (its connection dropped); the seq order is kept. */
  clearInputs(id: string): void {
    this.byId.get(id)?.inputs.clear();
  }

  /** A player's input queue (read its counters in tests and tools), or undefined. */
  inputsOf(id: string): Readonly<InputStream> | undefined {
    return this.byId.get(id)?.inputs;
  }

  /** Read-only lookup. */
  character(id: string): CharacterView | undefined {
    return this.byId.get(id);
  }

  /** Projectiles in flight (read-only view). */
  get projectileViews(): readonly ProjectileView[] {
    return this.projectiles;
  }

  /** What a client with the given view rectangle should receive (see {@link viewFor}). */
  viewFor(rect: ViewRect, caps?: ViewCaps): InterestView {
    return viewFor(this, rect, caps);
  }

  /**
   * Replaces the world (tests, tools, editors); planets keep their ownership, characters their
   * places. New rounds still generate worlds from the seed.
   */
  setWorld(world: World): void {
    this.world = world;
    this.counts = new Int32Array(world.planets.length * 2);
    for (const ch of this.characters) ch.queryX = Number.POSITIVE_INFINITY;
    for (const p of this.projectiles) p.queryX = Number.POSITIVE_INFINITY;
  }

  /** @internal Records an event of the current step. */
  emit(event: SimEvent): void {
    this.events.push(event);
  }

  /**
   * Runs every fixed step due after `elapsedMs` more milliseconds. Time is accumulated in integer
   * nanoseconds, so the chunking of the elapsed time never changes the result.
   */
  advance(elapsedMs: number): SimEvent[] {
    if (Number.isFinite(elapsedMs) && elapsedMs > 0) this.accumulatorNs += Math.round(elapsedMs * 1e6);
    const cap = this.options.maxCatchUpMs * 1e6;
    if (this.accumulatorNs > cap) this.accumulatorNs = Math.round(cap);
    const out: SimEvent[] = [];
    while (this.accumulatorNs >= this.stepNs) {
      this.accumulatorNs -= this.stepNs;
      for (const e of this.step()) out.push(e);
    }
    return out;
  }

  /** Runs exactly one fixed step and returns its events. */
  step(): SimEvent[] {
    this.events = [];
    if (this.tick % this.inputEvery === 0) {
      this.rewindsReplaced += applyQueuedInputs(
        this.characters,
        this.tick,
        this.maxRewindTicks,
        1000 / this.options.stepHz,
      );
    }
    const dt = this.dt;
    if (this.round.phase === 'ended') {
      this.round.endsIn -= dt;
      if (this.round.endsIn <= 0) this.startRound();
    } else {
      stepPlaying(this, dt, this.counts, (this.tick + 1) % this.pointSteps === 0);
    }
    this.tick++;
    this.history.record(this.tick, this.characters);
    return this.events;
  }

  /** New world, scores and statistics reset, everyone spawned spread over their team's half. */
  private startRound(): void {
    const seed = this.rng.nextUint32();
    this.world = generateWorld(seed, this.options.worldSize);
    this.counts = new Int32Array(this.world.planets.length * 2);
    this.projectiles.length = 0;
    resetRound(this, seed);
  }
}

/** Creates a simulation with a generated world (and `botCount` bots). */
export function createSimulation(options: SimulationOptions = {}): Simulation {
  return new Simulation(options);
}
