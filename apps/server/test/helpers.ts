import { matchMaker } from '@colyseus/core';
import type { Room as SdkRoom } from '@colyseus/sdk';
import { ColyseusTestServer } from '@colyseus/testing';
import {
  type DirectionsMessage,
  type GameState,
  type Planet,
  planetSdf,
  type SimEvent,
  type Simulation,
  type WelcomeMessage,
} from '@decla-red/game-core';
import type { Counter } from 'prom-client';
import type { OpsConfig } from '../src/config/ops-config.js';
import type { GameRoomOptions } from '../src/config/room-options.js';
import { gameMetrics } from '../src/metrics/metrics.js';
import { GameRoom } from '../src/room/GameRoom.js';
import type { Session } from '../src/room/session.js';
import { createGameServer, type GameServer } from '../src/server.js';

/** Budgets wide enough for a test that plays many clients from 127.0.0.1. */
export const ONE_ADDRESS_MANY_CLIENTS: Partial<OpsConfig> = {
  maxSocketsPerIp: 200,
  matchmakeRate: 1000,
  matchmakeBurst: 10_000,
  maxPrivateRoomsPerIp: 256,
  maxStreamsPerIp: 10_000,
};

/** A game server on a free 127.0.0.1 port with the testing SDK pointed at it. */
export interface TestGame {
  game: GameServer;
  colyseus: ColyseusTestServer;
  url: string;
}

/**
 * Starts a server whose rooms use `room` options; `variants` defines extra room names with other
 * options (server-side options always win over client ones, so each variant needs its own name).
 */
export async function startTestGame(
  room: GameRoomOptions = {},
  variants: Record<string, GameRoomOptions> = {},
  ops: Partial<OpsConfig> = {},
): Promise<TestGame> {
  // Tests connect many clients from 127.0.0.1: the per-address budgets are tested on their own.
  const game = createGameServer({ room: { seed: 7, ...room }, ops: { ...ONE_ADDRESS_MANY_CLIENTS, ...ops } });
  for (const [name, options] of Object.entries(variants)) {
    game.server.define(name, GameRoom, { ...room, seed: 7, ...options, name });
  }
  const { port, url } = await game.listen(0, '127.0.0.1');
  // ColyseusTestServer reads the port the server was asked for; give it the real one.
  (game.server as unknown as { port: number }).port = port;
  return { game, colyseus: new ColyseusTestServer(game.server), url };
}

/** Creates a room of `name` and returns the live room instance. */
export async function createGameRoom(name = 'decla.red'): Promise<GameRoom> {
  const created = await matchMaker.createRoom(name, {});
  return matchMaker.getLocalRoomById(created.roomId) as unknown as GameRoom;
}

/** Resolves when `predicate` holds, polling every 20 ms; rejects after `timeoutMs`. */
export async function until(predicate: () => boolean, timeoutMs = 5000, what = 'condition'): Promise<void> {
  const deadline = Date.now() + timeoutMs;
  while (!predicate()) {
    if (Date.now() > deadline) throw new Error(`timed out waiting for ${what}`);
    await new Promise((resolve) => setTimeout(resolve, 20));
  }
}

/** A point at least `clearance` from every planet's surface (no gravity there beyond 800). */
export function emptySpot(sim: Simulation, clearance = 1500): { x: number; y: number } {
  // Past the rim of the world if need be: nothing is generated out there.
  for (let r = 0; r < sim.world.size + 8000; r += 250) {
    for (let a = 0; a < Math.PI * 2; a += 0.3) {
      const x = Math.cos(a) * r;
      const y = Math.sin(a) * r;
      if (sim.world.planets.every((p) => planetSdf(p, x, y) > clearance)) return { x, y };
    }
  }
  throw new Error('no empty spot in this world');
}

/** The surface point on top (+y) of a planet, found by bisecting its SDF. */
export function planetTop(planet: Planet): { x: number; y: number } {
  let lo = 0;
  let hi = planet.boundRadius;
  for (let i = 0; i < 40; i++) {
    const mid = (lo + hi) / 2;
    if (planetSdf(planet, planet.x, planet.y + mid) < 0) lo = mid;
    else hi = mid;
  }
  return { x: planet.x, y: planet.y + hi };
}

/** Moves a character (by id) to a place, upright by `angle`, at rest. */
export function place(sim: Simulation, id: string, x: number, y: number, angle = 0): void {
  const ch = sim.byId.get(id);
  if (!ch) throw new Error(`no character ${id}`);
  ch.placeAt(x, y, angle);
}

/** A joined test client with everything it heard since joining. */
export interface Joined {
  client: SdkRoom<GameRoom, GameState>;
  welcome: Promise<WelcomeMessage>;
  events: SimEvent[];
  directions: DirectionsMessage[];
  rejected: { type: string; reason: string }[];
  /** `shutdown` notices received (see ServerMessage.shutdown). */
  shutdown: unknown[];
}

/** Joins `room` and registers the message handlers before the first patch can arrive. */
export async function join(t: TestGame, room: GameRoom, options: object): Promise<Joined> {
  const client = (await t.colyseus.sdk.joinById(room.roomId, options)) as unknown as SdkRoom<
    GameRoom,
    GameState
  >;
  const events: SimEvent[] = [];
  const directions: DirectionsMessage[] = [];
  const rejected: { type: string; reason: string }[] = [];
  const welcome = new Promise<WelcomeMessage>((resolve) => client.onMessage('welcome', resolve));
  client.onMessage('events', (batch: SimEvent[]) => events.push(...batch));
  client.onMessage('directions', (message: DirectionsMessage) => directions.push(message));
  client.onMessage('rejected', (message: { type: string; reason: string }) => rejected.push(message));
  const shutdown: unknown[] = [];
  client.onMessage('shutdown', (message: unknown) => shutdown.push(message));
  await client.waitForInitialState();
  return { client, welcome, events, directions, rejected, shutdown };
}

/** The room's session of a client (white-box: the room keeps them private). */
export function sessionOf(room: GameRoom, sessionId: string): Session {
  const session = (room as unknown as { sessions: Map<string, Session> }).sessions.get(sessionId);
  if (!session) throw new Error(`no session ${sessionId}`);
  return session;
}

/** Sum of a process metric's counter over the series whose labels match `labels`. */
export async function counted<L extends string>(
  pick: (m: ReturnType<typeof gameMetrics>) => Counter<L>,
  labels: Partial<Record<L, string>> = {},
): Promise<number> {
  const { values } = await pick(gameMetrics()).get();
  return values
    .filter((v) => Object.entries(labels).every(([k, x]) => (v.labels as Record<string, unknown>)[k] === x))
    .reduce((sum, v) => sum + v.value, 0);
}

/** Resolves with the close code when the SDK room leaves. */
export function leaveCode(joined: Joined): Promise<number> {
  joined.client.reconnection.enabled = false;
  return new Promise<number>((resolve) => joined.client.onLeave(resolve));
}

/** A valid input message (the game client's shape). */
export function input(seq: number, aimAngle = 0, moveX = 0, shoot = false) {
  return { seq, moveX, moveY: 0, aimX: Math.cos(aimAngle), aimY: Math.sin(aimAngle), shoot };
}
