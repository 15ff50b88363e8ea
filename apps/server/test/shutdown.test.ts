import { ColyseusSDK } from '@colyseus/sdk';
import type { ShutdownMessage } from '@decla-red/game-core';
import { afterAll, describe, expect, it } from 'vitest';
import { logLines, startGameProcess, stopAll } from './processes.js';

afterAll(stopAll);

describe('graceful shutdown of the CLI', () => {
  it('SIGTERM with 2 players and a room stream: "server restarting", 4001, stream ended, exit 0 in time', async () => {
    const { spawned, ready } = startGameProcess(['--port', '0', '--bot-count', '1', '--drain-seconds', '5']);
    const url = await ready;
    const sdk = new ColyseusSDK(url.replace('http', 'ws'));
    const players = [
      await sdk.joinOrCreate('decla.red', { playerName: 'one' }),
      await sdk.joinOrCreate('decla.red', { playerName: 'two' }),
    ];
    const notices = players.map(
      (room) => new Promise<ShutdownMessage>((resolve) => room.onMessage('shutdown', resolve)),
    );
    const codes = players.map((room) => new Promise<number>((resolve) => room.onLeave(resolve)));
    for (const room of players) room.onMessage('*', () => {});
    const stream = (await fetch(`${url}/rooms/stream`)).body?.getReader();
    if (!stream) throw new Error('no stream');
    await stream.read();
    // Ended means the server closed the stream cleanly (done); a reset connection is not that.
    const streamEnded = (async () => {
      for (;;) if ((await stream.read()).done) return true;
    })().catch(() => false);
    const started = Date.now();
    spawned.child.kill('SIGTERM');
    const code = await spawned.exited;
    const seconds = (Date.now() - started) / 1000;
    console.log(`shutdown: exit ${code} after ${seconds.toFixed(2)} s (drain limit 5 s)`);
    expect(code).toBe(0);
    expect(seconds).toBeLessThan(5 + 2);
    expect(await Promise.all(notices)).toEqual([
      { reason: 'server restarting', drainSeconds: 5 },
      { reason: 'server restarting', drainSeconds: 5 },
    ]);
    expect(await Promise.all(codes)).toEqual([4001, 4001]);
    expect(await streamEnded).toBe(true);
    const lines = logLines(spawned);
    expect(spawned.output()).not.toMatch(/unhandled|uncaught/i);
    expect(lines.filter((l) => l['level'] === 50 || l['level'] === 60)).toEqual([]);
    expect(lines.find((l) => l['msg'] === 'shut down')).toMatchObject({ inTime: true });
    expect(lines.filter((l) => l['msg'] === 'player dropped').map((l) => l['code'])).toEqual([4001, 4001]);
  }, 120_000);
});
