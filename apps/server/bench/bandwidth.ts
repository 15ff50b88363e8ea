/**
 * Deterministic bandwidth model: the room's own sync, interest and fan-out code on a simulated
 * clock, with Colyseus' real encoder (one shared `encode`, one `encodeView` per client, as
 * SchemaSerializer does) and msgpack for messages. No sockets and no wall clock, so two cadence
 * profiles run on the identical game and compare byte for byte whatever else loads the machine.
 */
import { createRequire } from 'node:module';
import { Encoder } from '@colyseus/schema';
import {
  clampViewArea,
  createSimulation,
  GameState,
  inputFrame,
  Rng,
  SelfState,
  type SimEvent,
  type Simulation,
  type ViewRect,
  viewFocus,
} from '@decla-red/game-core';
import { worldSizeFor } from '../src/config/room-options.js';
import { duePatchMessages } from '../src/room/cadence.js';
import { compactEvent, directionsFor, eventsFor } from '../src/room/fanout.js';
import { ClientInterest } from '../src/room/interest.js';
import { minimapFor } from '../src/room/minimap.js';
import { StateSync } from '../src/room/state-sync.js';
import { visibleEntities } from '../src/room/visibility.js';
import type { BandwidthProfile } from './bandwidth-profiles.js';
import { percentile } from './stats.js';

// msgpackr is what Colyseus packs messages with; take the copy @colyseus/core resolves.
const coreRequire = createRequire(createRequire(import.meta.url).resolve('@colyseus/core'));
const { Packr } = coreRequire('msgpackr') as {
  Packr: new (options: object) => { pack(value: unknown): Uint8Array };
};
const packr = new Packr({ useRecords: false });
/** A message frame: the ROOM_DATA code, the packed type and the packed payload. */
const messageBytes = (type: string, payload: unknown) =>
  1 + packr.pack(type).byteLength + packr.pack(payload).byteLength;

/** Events as the room sent them before room/fanout.ts dropped the shooter-only fields for others. */
function fullEvent(event: SimEvent): Record<string, unknown> {
  const out: Record<string, unknown> = {};
  for (const [key, value] of Object.entries(event)) {
    if (key === 'tick' && event.type !== 'shot') continue;
    out[key] = typeof value === 'number' && !Number.isInteger(value) ? Math.round(value) : value;
  }
  return out;
}

/** Per-client bytes per second of one profile in one room size. */
export interface BandwidthResult {
  readonly profile: string;
  readonly characters: number;
  readonly clients: number;
  readonly mean: number;
  readonly p95: number;
  readonly max: number;
  /** Mean per client per second by kind: `patch` and each message type. */
  readonly byKind: Readonly<Record<string, number>>;
  /** Kills per minute in the measured window (mean over seeds): how much fighting it saw. */
  readonly killsPerMinute: number;
}

const PHYSICS_HZ = 200;
const PATCH_HZ = 20;

/** Humans that wander and shoot like the load test's bot clients (a new input every 100 ms). */
function steer(sim: Simulation, ids: readonly string[], rng: Rng, headings: number[]): void {
  ids.forEach((id, i) => {
    const heading = (headings[i] ?? 0) + (rng.next() - 0.5) * 0.8;
    headings[i] = heading;
    sim.setInput(
      id,
      inputFrame({
        moveX: Math.cos(heading),
        moveY: Math.sin(heading),
        aimX: Math.cos(heading + 1),
        aimY: Math.sin(heading + 1),
        shoot: rng.next() < 0.5,
      }),
    );
  });
}

/** The stretch of game time measured, from the first step (everyone spawns then). */
export interface ModelWindow {
  /** Game seconds before measuring: 0–5 s is the round start, squads still around their spawn planets. */
  readonly warmupSeconds: number;
  readonly seconds: number;
  /** World seeds; the clients of every seed are pooled into one sample. */
  readonly seeds: readonly number[];
}

/**
 * Runs a room of `characters` (`clients` humans, bots for the rest, the default scaled world) for
 * `window.seconds` of game time after `window.warmupSeconds`, once per seed, and measures what each
 * client would receive; mean, p95 and max are over all clients of all seeds.
 */
export function modelBandwidth(
  profile: BandwidthProfile,
  characters: number,
  clients: number,
  window: ModelWindow,
): BandwidthResult {
  const rates: number[] = [];
  const byKind = new Map<string, number>();
  let kills = 0;
  for (const seed of window.seeds) {
    const run = modelRun(profile, characters, clients, window, seed);
    rates.push(...run.rates);
    kills += run.kills;
    for (const [kind, bytes] of run.byKind) byKind.set(kind, (byKind.get(kind) ?? 0) + bytes);
  }
  const perClientSecond = window.seconds * rates.length;
  return {
    profile: profile.name,
    characters,
    clients,
    mean: rates.reduce((a, b) => a + b, 0) / Math.max(1, rates.length),
    p95: percentile(rates, 95),
    max: percentile(rates, 100),
    byKind: Object.fromEntries([...byKind].map(([kind, bytes]) => [kind, bytes / perClientSecond])),
    killsPerMinute: (kills * 60) / (window.seconds * Math.max(1, window.seeds.length)),
  };
}

/** One seed's run: each client's bytes per second, and the bytes by kind over all clients. */
function modelRun(
  profile: BandwidthProfile,
  characters: number,
  clients: number,
  { warmupSeconds, seconds }: ModelWindow,
  seed: number,
): { rates: number[]; byKind: Map<string, number>; kills: number } {
  const sim = createSimulation({
    seed,
    worldSize: worldSizeFor(characters),
    botCount: characters,
    stepHz: PHYSICS_HZ,
    scoreLimit: Number.POSITIVE_INFINITY,
  });
  const state = new GameState();
  const sync = new StateSync(state, sim, profile.cadence);
  const encoder = new Encoder(state);
  const ids = Array.from({ length: clients }, (_, i) => `client-${i}`);
  const interests = new Map<string, ClientInterest>();
  for (const id of ids) {
    sim.joinHuman(id, id);
    state.self.set(id, new SelfState());
    interests.set(id, new ClientInterest());
  }
  sync.sync();
  const rng = new Rng(seed ^ 0x5eed);
  const headings = ids.map(() => rng.next() * Math.PI * 2);
  const sent = new Map(ids.map((id) => [id, 0]));
  const byKind = new Map<string, number>();
  const count = (id: string, kind: string, bytes: number, measuring: boolean) => {
    if (!measuring) return;
    sent.set(id, (sent.get(id) ?? 0) + bytes);
    byKind.set(kind, (byKind.get(kind) ?? 0) + bytes);
  };
  const rectOf = (id: string, interest: ClientInterest): ViewRect => {
    const focus = viewFocus(sim, id);
    return clampViewArea({
      x: focus?.x ?? 0,
      y: focus?.y ?? 0,
      width: interest.width,
      height: interest.height,
    });
  };
  let kills = 0;
  const slim = profile.fanout === 'slim';
  const patches = Math.round((warmupSeconds + seconds) * PATCH_HZ);
  const stepsPerPatch = PHYSICS_HZ / PATCH_HZ;
  for (let patch = 0; patch < patches; patch++) {
    const measuring = patch >= warmupSeconds * PATCH_HZ;
    const events: SimEvent[] = [];
    for (let s = 0; s < stepsPerPatch; s++) {
      if (sim.tick % (PHYSICS_HZ / 10) === 0) steer(sim, ids, rng, headings);
      for (const event of sim.step()) events.push(event);
    }
    if (measuring) kills += events.filter((e) => e.type === 'kill').length;
    const rects = new Map(ids.map((id) => [id, rectOf(id, interests.get(id) as ClientInterest)]));
    sync.sync([...rects.values()]);
    const due = duePatchMessages(patch, PATCH_HZ, profile.cadence);
    const minimap = due.minimap ? minimapFor(sim, profile.minimapUnit) : null;
    const offscreen = new Map<string, ReturnType<Simulation['viewFor']>['offscreen']>();
    for (const id of ids) {
      const interest = interests.get(id) as ClientInterest;
      const seen = sim.viewFor(rects.get(id) as ViewRect, profile.caps);
      const rect = slim ? rects.get(id) : undefined;
      interest.update(visibleEntities(state, seen, id, rect, (e) => interest.sees(e)));
      offscreen.set(id, seen.offscreen);
    }
    // As SchemaSerializer.applyPatches: shared changes once, then each client's view on top.
    const it = { offset: 1 };
    encoder.encode(it);
    const shared = it.offset;
    for (const id of ids) {
      const interest = interests.get(id) as ClientInterest;
      count(id, 'patch', encoder.encodeView(interest.view, shared, it).byteLength, measuring);
      const team = sim.character(id)?.team ?? 0;
      const rect = rects.get(id) as ViewRect;
      const mine = slim
        ? eventsFor(sim, events, rect, id, profile.caps.margin).map((e) => compactEvent(e, id))
        : eventsFor(sim, events, rect, id, profile.caps.margin, Infinity).map(fullEvent);
      if (mine.length > 0) count(id, 'events', messageBytes('events', mine), measuring);
      if (due.directions) {
        const message = directionsFor(offscreen.get(id) ?? [], team);
        count(id, 'directions', messageBytes('directions', message), measuring);
      }
      if (minimap) count(id, 'minimap', messageBytes('minimap', minimap[team]), measuring);
    }
    encoder.discardChanges();
  }
  return { rates: [...sent.values()].map((bytes) => bytes / seconds), byKind, kills };
}
