import { type ChildProcess, spawn } from 'node:child_process';
import { existsSync } from 'node:fs';
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';
import { ColyseusSDK } from '@colyseus/sdk';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { RoomListing } from '../src/http/routes.js';

const REDIS = '/usr/bin/redis-server';
const serverDir = fileURLToPath(new URL('..', import.meta.url));
const children: ChildProcess[] = [];

function freePort(): Promise<number> {
  return new Promise((resolve, reject) => {
    const probe = createServer();
    probe.once('error', reject);
    probe.listen(0, '127.0.0.1', () => {
      const address = probe.address();
      probe.close(() => resolve(typeof address === 'object' && address ? address.port : 0));
    });
  });
}

/** Spawns a child and resolves with the first match of `pattern` in its output. */
function start(
  command: string,
  args: string[],
  pattern: RegExp,
  env: NodeJS.ProcessEnv = {},
): Promise<string> {
  const child = spawn(command, args, { cwd: serverDir, env: { ...process.env, ...env }, stdio: 'pipe' });
  children.push(child);
  return new Promise((resolve, reject) => {
    let output = '';
    const timer = setTimeout(
      () => reject(new Error(`${command} did not start within 90 s:\n${output}`)),
      90_000,
    );
    const onData = (chunk: Buffer) => {
      output += chunk.toString();
      const match = pattern.exec(output);
      if (match) {
        clearTimeout(timer);
        resolve(match[1] ?? match[0]);
      }
    };
    child.stdout?.on('data', onData);
    child.stderr?.on('data', onData);
    child.once('exit', (code) => reject(new Error(`${command} exited with ${code}:\n${output}`)));
  });
}

/** One game server process from source (tsx), sharing matchmaking through Redis. */
function startGameProcess(redisUrl: string, name: string): Promise<string> {
  const tsx = `${serverDir}node_modules/.bin/tsx`;
  return start(
    tsx,
    [
      '--tsconfig',
      'tsconfig.tsx.json',
      '--conditions=source',
      'src/cli.ts',
      '--port',
      '0',
      '--bot-count',
      '2',
    ],
    /listening on (http:\/\/[\d.:]+)/,
    { REDIS_URL: redisUrl, SERVER_NAME: name, GAME_DIR: '/nonexistent', DOCS_DIR: '/nonexistent' },
  );
}

async function listing(url: string): Promise<RoomListing[]> {
  return (await (await fetch(`${url}/rooms`)).json()) as RoomListing[];
}

const haveRedis = existsSync(REDIS);
if (!haveRedis)
  console.warn(`redis scale-out test skipped: ${REDIS} is not installed (apt-get install redis-server)`);

describe.skipIf(!haveRedis)('scale-out over Redis', () => {
  let a = '';
  let b = '';

  beforeAll(async () => {
    const port = await freePort();
    await start(
      REDIS,
      ['--port', String(port), '--bind', '127.0.0.1', '--save', '', '--appendonly', 'no'],
      /Ready to accept connections/,
    );
    const redisUrl = `redis://127.0.0.1:${port}`;
    [a, b] = await Promise.all([startGameProcess(redisUrl, 'alpha'), startGameProcess(redisUrl, 'beta')]);
  }, 200_000);

  afterAll(async () => {
    for (const child of children.reverse()) {
      if (child.exitCode !== null) continue;
      const exited = new Promise((resolve) => child.once('exit', resolve));
      child.kill('SIGTERM');
      await Promise.race([exited, new Promise((resolve) => setTimeout(resolve, 3000))]);
      if (child.exitCode === null) child.kill('SIGKILL');
    }
  });

  it('lists the rooms of both processes and lets a client reach a room hosted by the other one', async () => {
    let rooms: RoomListing[] = [];
    for (let i = 0; i < 50 && new Set(rooms.map((r) => r.processId)).size < 2; i++) {
      rooms = await listing(a);
      await new Promise((resolve) => setTimeout(resolve, 100));
    }
    expect(new Set(rooms.map((r) => r.processId)).size).toBe(2);
    expect(rooms.map((r) => r.name).sort()).toEqual(['alpha', 'beta']);
    expect((await listing(b)).map((r) => r.roomId).sort()).toEqual(rooms.map((r) => r.roomId).sort());

    // Ask process A's matchmaker for the room that lives in process B.
    const remote = rooms.find((r) => r.name === 'beta');
    if (!remote) throw new Error('no beta room');
    const sdk = new ColyseusSDK(a.replace('http', 'ws'));
    const room = await sdk.joinById(remote.roomId, { playerName: 'traveller' });
    try {
      expect(room.roomId).toBe(remote.roomId);
      let players = 0;
      for (let i = 0; i < 50 && players < 1; i++) {
        players = (await listing(b)).find((r) => r.roomId === remote.roomId)?.players ?? 0;
        await new Promise((resolve) => setTimeout(resolve, 100));
      }
      expect(players).toBe(1);
    } finally {
      await room.leave();
    }
  }, 30_000);
});
