import { spawnSync } from 'node:child_process';
import { ColyseusSDK, type Room } from '@colyseus/sdk';
import type { ShutdownMessage } from '@decla-red/game-core';
import { afterEach, describe, expect, it } from 'vitest';
import type { RoomListing } from '../src/http/routes.js';
import { freePort, logLines, type Spawned, start, startGameProcess, stopAll } from './processes.js';

const haveRedis = spawnSync('redis-server', ['--version']).status === 0;
// `./run test` sets CI_REQUIRE_REDIS=1: there a missing redis-server fails these tests.
const required = process.env['CI_REQUIRE_REDIS'] === '1';
const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

afterEach(stopAll);

async function startRedis(port: number): Promise<Spawned> {
  const started = start(
    'redis-server',
    ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
    /Ready to accept connections/,
  );
  await started.ready;
  return started.spawned;
}

async function killRedis(redis: Spawned, url: string): Promise<void> {
  redis.child.kill('SIGKILL');
  await redis.exited;
  await until(10_000, '/health 503', async () => (await fetch(`${url}/health`)).status === 503);
}

async function until(ms: number, what: string, check: () => Promise<boolean>): Promise<number> {
  const started = Date.now();
  while (!(await check().catch(() => false))) {
    if (Date.now() - started > ms) throw new Error(`timed out after ${ms} ms waiting for ${what}`);
    await sleep(100);
  }
  return Date.now() - started;
}

async function gauge(url: string, name: string): Promise<number> {
  const text = await (await fetch(`${url}/metrics`)).text();
  return Number(new RegExp(`^${name} (\\S+)$`, 'm').exec(text)?.[1]);
}

/** Joins (private: opens a private room) with handlers for every message type. */
async function player(sdk: ColyseusSDK, options: object): Promise<Room> {
  const room = await sdk.joinOrCreate('decla.red', { playerName: 'p', ...options });
  room.onMessage('*', () => {});
  room.reconnection.enabled = false;
  return room;
}

const closed = (room: Room) => new Promise<number>((resolve) => room.onLeave(resolve));

const env = (redisPort: number) => ({
  REDIS_URL: `redis://127.0.0.1:${redisPort}`,
  MAX_PRIVATE_ROOMS_PER_IP: '16',
  MATCHMAKE_BURST: '100',
  MAX_SOCKETS_PER_IP: '100',
});

describe.skipIf(!haveRedis && !required)('a Redis outage mid-game (real redis-server, killed)', () => {
  it('empty room disposes, consented leave closes, expiring window is quiet, listings heal', async () => {
    const redisPort = await freePort();
    let redis = await startRedis(redisPort);
    const game = startGameProcess(
      ['--port', '0', '--bot-count', '0', '--reconnect-seconds', '2', '--max-private-rooms', '8'],
      env(redisPort),
    );
    const url = await game.ready;
    const sdk = new ColyseusSDK(url.replace('http', 'ws'));
    const privates = [];
    for (let i = 0; i < 8; i++) privates.push(await player(sdk, { private: true }));
    const [leaver, dropper, stayer] = [await player(sdk, {}), await player(sdk, {}), await player(sdk, {})];
    expect(await gauge(url, 'decla_rooms')).toBe(9);

    await killRedis(redis, url);
    // (1) A consented leave completes and its socket closes.
    const leaveStarted = Date.now();
    const leaveCode = closed(leaver);
    await leaver.leave();
    expect(await leaveCode).toBe(4000);
    const leaveMs = Date.now() - leaveStarted;
    // (2) A private room emptied during the outage disposes: its slot and metric come back.
    const emptied = privates.shift() as Room;
    await emptied.leave();
    const disposeMs = await until(
      5000,
      'the emptied room disposed',
      async () => (await gauge(url, 'decla_rooms')) === 8,
    );
    // (3) A dropped player's reconnection window (2 s) expires during the outage.
    const dropCode = closed(dropper);
    dropper.send('view', { width: 1, height: 1, padding: 'x'.repeat(8000) });
    expect(await dropCode).toBeGreaterThanOrEqual(1000);
    await sleep(3000);

    redis = await startRedis(redisPort);
    await until(15_000, '/health 200', async () => (await fetch(`${url}/health`)).status === 200);
    // (4) Listings show the right player count: only the stayer is left in the public room.
    const listedMs = await until(10_000, 'public room listed with 1 player', async () => {
      const rooms = (await (await fetch(`${url}/rooms`)).json()) as RoomListing[];
      return rooms.length === 1 && rooms[0]?.players === 1;
    });
    // 8 of 8 private rooms open again, and not a ninth.
    privates.push(await player(sdk, { private: true }));
    await expect(player(sdk, { private: true })).rejects.toThrow(/no private room free/);
    expect(await gauge(url, 'decla_rooms')).toBe(9);

    const lines = logLines(game.spawned);
    const unhandled = lines.filter(
      (l) => l['event'] === 'unhandledRejection' || l['event'] === 'uncaughtException',
    );
    expect(unhandled).toEqual([]);
    expect(game.spawned.output()).not.toMatch(/Unhandled/);
    const skipped = lines.filter(
      (l) => l['msg'] === 'Redis away: write skipped, re-registration repairs it on recovery',
    );
    const kinds = skipped.map((l) => String(l['kind']));
    expect(new Set(kinds).size).toBe(kinds.length);
    expect(lines.filter((l) => l['msg'] === 'player dropped').length).toBe(1);
    console.log(
      `redis outage: consented leave closed in ${leaveMs} ms, emptied private room disposed in ${disposeMs} ms, ` +
        `reconnection window expired without unhandled rejections, listing healed ${listedMs} ms after /health 200, ` +
        `writes skipped once-logged: ${kinds.join(', ')}`,
    );
    for (const room of [...privates, stayer]) await room.leave();
  }, 90_000);

  it('SIGTERM during the outage still tells every player and closes with 4001', async () => {
    const redisPort = await freePort();
    const redis = await startRedis(redisPort);
    const game = startGameProcess(
      ['--port', '0', '--bot-count', '0', '--drain-seconds', '5'],
      env(redisPort),
    );
    const url = await game.ready;
    const sdk = new ColyseusSDK(url.replace('http', 'ws'));
    const players = [await player(sdk, {}), await player(sdk, {})];
    const notices = players.map(
      (room) => new Promise<ShutdownMessage>((resolve) => room.onMessage('shutdown', resolve)),
    );
    const codes = players.map(closed);
    await killRedis(redis, url);
    const started = Date.now();
    game.spawned.child.kill('SIGTERM');
    const exit = await game.spawned.exited;
    const seconds = (Date.now() - started) / 1000;
    expect(await Promise.all(notices)).toEqual([
      { reason: 'server restarting', drainSeconds: 5 },
      { reason: 'server restarting', drainSeconds: 5 },
    ]);
    expect(await Promise.all(codes)).toEqual([4001, 4001]);
    expect(exit).toBe(0);
    expect(logLines(game.spawned).find((l) => l['msg'] === 'shut down')).toMatchObject({ inTime: true });
    console.log(
      `SIGTERM during outage: both players told, 4001 each, exit ${exit} after ${seconds.toFixed(2)} s`,
    );
  }, 60_000);
});
