import { spawnSync } from 'node:child_process';
import { ColyseusSDK, type Room } from '@colyseus/sdk';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { RoomListing } from '../src/http/routes.js';
import { freePort, logLines, type Spawned, start, startGameProcess, stopAll } from './processes.js';

const haveRedis = spawnSync('redis-server', ['--version']).status === 0;
// `./run test` provisions redis-server and sets CI_REQUIRE_REDIS=1: there a missing one fails.
const required = process.env['CI_REQUIRE_REDIS'] === '1';
if (!haveRedis && !required) {
  console.warn('redis scale-out tests skipped: redis-server is not on PATH (apt-get install redis-server)');
}

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

async function listing(url: string): Promise<RoomListing[]> {
  return (await (await fetch(`${url}/rooms`)).json()) as RoomListing[];
}

async function health(url: string): Promise<{ status: number; body: Record<string, unknown> }> {
  const response = await fetch(`${url}/health`);
  return { status: response.status, body: (await response.json()) as Record<string, unknown> };
}

/** Polls `check` every 100 ms; resolves with the seconds it took, rejects after `timeoutMs`. */
async function within(timeoutMs: number, what: string, check: () => Promise<boolean>): Promise<number> {
  const started = Date.now();
  while (!(await check().catch(() => false))) {
    if (Date.now() - started > timeoutMs)
      throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
    await sleep(100);
  }
  return (Date.now() - started) / 1000;
}

describe.skipIf(!haveRedis && !required)('scale-out over Redis', () => {
  let redisPort = 0;
  let redis: Spawned;
  const game: Spawned[] = [];
  let a = '';
  let b = '';

  const startRedis = async () => {
    const started = start(
      'redis-server',
      ['--port', String(redisPort), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
      /Ready to accept connections/,
    );
    redis = started.spawned;
    await started.ready;
  };

  beforeAll(async () => {
    redisPort = await freePort();
    await startRedis();
    const redisUrl = `redis://127.0.0.1:${redisPort}`;
    const alpha = startGameProcess(['--port', '0', '--bot-count', '2'], {
      REDIS_URL: redisUrl,
      SERVER_NAME: 'alpha',
    });
    const beta = startGameProcess(['--port', '0', '--bot-count', '2'], {
      REDIS_URL: redisUrl,
      SERVER_NAME: 'beta',
    });
    game.push(alpha.spawned, beta.spawned);
    [a, b] = await Promise.all([alpha.ready, beta.ready]);
  }, 200_000);

  afterAll(stopAll);

  const bothListed = async (url: string) => {
    const rooms = await listing(url);
    return new Set(rooms.map((r) => r.name)).size === 2 && new Set(rooms.map((r) => r.processId)).size === 2;
  };

  it('lists the rooms of both processes and lets a client reach a room hosted by the other one', async () => {
    await within(5000, 'both rooms listed', () => bothListed(a));
    const rooms = await listing(a);
    expect(rooms.map((r) => r.name).sort()).toEqual(['alpha', 'beta']);
    expect((await listing(b)).map((r) => r.roomId).sort()).toEqual(rooms.map((r) => r.roomId).sort());

    // Ask process A's matchmaker for the room that lives in process B.
    const remote = rooms.find((r) => r.name === 'beta');
    if (!remote) throw new Error('no beta room');
    const sdk = new ColyseusSDK(a.replace('http', 'ws'));
    const room = await sdk.joinById(remote.roomId, { playerName: 'traveller' });
    try {
      expect(room.roomId).toBe(remote.roomId);
      await within(5000, 'the player counted', async () =>
        (await listing(b)).some((r) => r.roomId === remote.roomId && r.players === 1),
      );
    } finally {
      await room.leave();
    }
  }, 30_000);

  it('survives losing Redis: players keep playing, joins get a clear 503, health recovers, rooms re-register', async () => {
    await within(5000, 'both rooms listed', () => bothListed(a));
    const rooms = await listing(a);
    const home = (name: string) => rooms.find((r) => r.name === name)?.roomId ?? '';
    const players: Array<{ room: Room; patches: number }> = [];
    for (const [url, name] of [
      [a, 'alpha'],
      [b, 'beta'],
    ] as const) {
      const room = await new ColyseusSDK(url.replace('http', 'ws')).joinById(home(name), {
        playerName: name,
      });
      room.onMessage('*', () => {});
      const player = { room, patches: 0 };
      room.onStateChange(() => player.patches++);
      players.push(player);
    }

    redis.child.kill('SIGKILL');
    await redis.exited;
    const killedAt = Date.now();
    const atKill = players.map((p) => p.patches);
    const degraded = await within(10_000, 'both /health at 503', async () =>
      (await Promise.all([health(a), health(b)])).every((h) => h.status === 503),
    );
    const down = await health(a);
    expect(down.body).toMatchObject({ ok: false, reason: expect.stringMatching(/Redis is unreachable/) });

    const joinStarted = Date.now();
    const refused = await new ColyseusSDK(a.replace('http', 'ws'))
      .joinOrCreate('decla.red', { playerName: 'during outage' })
      .then(
        () => null,
        (error: unknown) => error as { code?: number; message?: string },
      );
    const refusedIn = (Date.now() - joinStarted) / 1000;
    expect(refused?.message).toMatch(/matchmaking unavailable: Redis is unreachable/);
    expect(refused?.message).not.toMatch(
      /Connection is closed|max retries|ECONNREFUSED|Stream isn't writeable/,
    );
    expect(refused?.code).toBe(503);

    // Three seconds into the outage both games still run and both players still receive patches.
    await sleep(Math.max(0, 3000 - (Date.now() - killedAt)));
    const duringOutage = players.map((p, i) => p.patches - (atKill[i] ?? 0));
    for (const count of duringOutage) expect(count).toBeGreaterThan(20);
    for (const player of players) {
      player.room.send('input', { seq: 1, moveX: 1, moveY: 0, aimX: 1, aimY: 0, shoot: true });
    }
    expect(game.map((g) => g.child.exitCode)).toEqual([null, null]);

    // Redis comes back empty (no persistence): it knows no room and no process.
    await startRedis();
    const restartedAt = Date.now();
    let lastHealth: unknown[] = [];
    const healthy = await within(15_000, 'both /health at 200', async () => {
      lastHealth = await Promise.all([health(a), health(b)]);
      return (lastHealth as Array<{ status: number }>).every((h) => h.status === 200);
    }).catch((error: Error) => {
      const redisLines = game.map((g) => logLines(g).filter((l) => String(l['msg']).includes('Redis')));
      throw new Error(`${error.message}: ${JSON.stringify(lastHealth)} ${JSON.stringify(redisLines)}`);
    });
    const relisted = await within(15_000, 'both rooms listed again', () => bothListed(a));
    const rejoined = await new ColyseusSDK(a.replace('http', 'ws')).joinById(home('beta'), {
      playerName: 'after outage',
    });
    expect(rejoined.roomId).toBe(home('beta'));
    await rejoined.leave();
    expect(game.map((g) => g.child.exitCode)).toEqual([null, null]);
    for (const player of players) expect(player.room.connection.isOpen).toBe(true);

    const output = game.map((g) => g.output()).join('\n');
    expect(output).not.toMatch(/\[ioredis\] Unhandled error event/);
    const unhandled = game.flatMap((g) => logLines(g)).filter((l) => l['event'] === 'unhandledRejection');
    const lost = game
      .flatMap((g) => logLines(g))
      .filter((l) => l['msg'] === 'Redis connection lost; rooms keep running');
    expect(lost.length).toBe(2);
    // Colyseus' own fire-and-forget Redis calls fail during the outage too; none may go unhandled.
    expect(unhandled.map((l) => (l['err'] as { message?: string } | undefined)?.message)).toEqual([]);
    console.log(
      `redis outage: /health 503 after ${degraded.toFixed(2)} s, join refused in ${refusedIn.toFixed(2)} s, ` +
        `patches in the first 3 s of the outage ${duringOutage.join(' / ')}, ` +
        `/health 200 ${healthy.toFixed(2)} s after Redis restarted empty, rooms listed again after ` +
        `${(healthy + relisted).toFixed(2)} s (${((Date.now() - restartedAt) / 1000).toFixed(2)} s incl. rejoin), ` +
        `unhandled rejections logged by the guard: ${unhandled.length}` +
        ` (${unhandled.map((l) => (l['err'] as { message?: string } | undefined)?.message).join('; ')})`,
    );
    for (const player of players) await player.room.leave();
  }, 90_000);
});
