import { matchMaker } from '@colyseus/core';
import type { ShutdownMessage } from '@decla-red/game-core';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { GameRoom } from '../src/room/GameRoom.js';
import { createGameRoom, join, startTestGame, type TestGame, until } from './helpers.js';
import { captureLogs, watchFaults } from './log-capture.js';

const sleep = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));

let t: TestGame | undefined;
let watch: ReturnType<typeof watchFaults>;
let logs: ReturnType<typeof captureLogs>;

beforeEach(() => {
  logs = captureLogs();
  watch = watchFaults();
});
afterEach(async () => {
  vi.restoreAllMocks();
  await t?.game.close();
  t = undefined;
  // Late rejections (a timer after close) would show up here.
  await sleep(100);
  watch.stop();
  expect(watch.faults).toEqual([]);
});

describe('no crash path', () => {
  it('shuts down with 2 connected players: "server restarting", close 4001 through onDrop, nothing unhandled', async () => {
    t = await startTestGame({ botCount: 1, reconnectSeconds: 20 });
    const drop = vi.spyOn(GameRoom.prototype, 'onDrop');
    const room = await createGameRoom();
    const players = [
      await join(t, room, { playerName: 'first' }),
      await join(t, room, { playerName: 'second' }),
    ];
    const notices = players.map(
      (p) => new Promise<ShutdownMessage>((resolve) => p.client.onMessage('shutdown', resolve)),
    );
    const codes = players.map((p) => new Promise<number>((resolve) => p.client.onLeave(resolve)));
    const started = Date.now();
    const closing = t.game.close();
    // No new seats from the moment the shutdown starts.
    const late = await fetch(`${t.url}/matchmake/joinOrCreate/decla.red`, {
      method: 'POST',
      headers: { 'content-type': 'application/json' },
      body: JSON.stringify({ playerName: 'late' }),
    }).catch(() => null);
    expect(late === null || late.status === 503).toBe(true);
    expect(await closing).toBe(true);
    expect(Date.now() - started).toBeLessThan(5000);
    expect(await Promise.all(notices)).toEqual([
      { reason: 'server restarting', drainSeconds: 10 },
      { reason: 'server restarting', drainSeconds: 10 },
    ]);
    expect(await Promise.all(codes)).toEqual([4001, 4001]);
    expect(drop.mock.calls.map((call) => call[1])).toEqual([4001, 4001]);
    t = undefined;
  });

  it('gives up waiting after the drain time when a room does not close', async () => {
    t = await startTestGame({ botCount: 1 }, {}, { drainSeconds: 0.5 });
    const room = await createGameRoom();
    await join(t, room, { playerName: 'stuck' });
    // A room that ignores the shutdown (a host's override, a hung handler).
    vi.spyOn(room, 'onBeforeShutdown').mockImplementation(() => {});
    const started = Date.now();
    expect(await t.game.close()).toBe(false);
    expect(Date.now() - started).toBeGreaterThanOrEqual(450);
    expect(Date.now() - started).toBeLessThan(3000);
    expect(logs.lines.find((l) => l['msg'] === 'drain time over')).toMatchObject({ inTime: false });
    await room.disconnect();
    t = undefined;
  });

  it('keeps a room running while the driver rejects every call it has', async () => {
    t = await startTestGame({ botCount: 2 });
    const room = await createGameRoom();
    const player = await join(t, room, { playerName: 'meta' });
    const other = await join(t, room, { playerName: 'other' });
    const driver = matchMaker.driver as unknown as Record<string, unknown>;
    const names = new Set<string>();
    for (let o: object | null = driver; o && o !== Object.prototype; o = Object.getPrototypeOf(o)) {
      for (const name of Object.getOwnPropertyNames(o)) {
        if (name !== 'constructor' && typeof driver[name] === 'function') names.add(name);
      }
    }
    const spies = [...names].map((name) =>
      vi
        .spyOn(driver as Record<string, () => unknown>, name)
        .mockRejectedValue(new Error(`driver ${name} unreachable (test)`)),
    );
    expect(names).toEqual(
      expect.objectContaining(new Set(['persist', 'update', 'remove', 'query', 'findOne'])),
    );
    // A player leaving brings a bot back: the listing changes and the room writes it.
    other.client.reconnection.enabled = false;
    const otherLeft = other.client.leave();
    await until(() => spies.some((s) => s.mock.calls.length > 0), 3000, 'a driver call');
    let patches = 0;
    player.client.onStateChange(() => patches++);
    await until(() => patches >= 5, 3000, 'patches after the failed writes');
    await until(
      () => logs.lines.some((l) => l['msg'] === 'matchmaking store write failed; the room goes on'),
      2000,
      'the logged failure',
    );
    // The leave completes although its listing update failed: the socket is closed.
    await otherLeft;
    expect(other.client.connection.isOpen).toBe(false);
    expect(matchMaker.getLocalRoomById(room.roomId)).toBe(room);
    // Listings fail loudly but answer: the HTTP side reports it instead of hanging.
    expect((await fetch(`${t.url}/rooms`)).status).toBe(503);
    expect(player.client.connection.isOpen).toBe(true);
    vi.restoreAllMocks();
  });

  it('isolates a room whose simulation and patch phase throw; another room keeps patching', async () => {
    t = await startTestGame({ botCount: 1 });
    const broken = await createGameRoom();
    const healthy = await createGameRoom();
    const victim = await join(t, broken, { playerName: 'victim' });
    const bystander = await join(t, healthy, { playerName: 'bystander' });
    vi.spyOn(broken.sim, 'advance').mockImplementation(() => {
      throw new Error('step exploded (test)');
    });
    const sync = (broken as unknown as { sync: { sync(): boolean } }).sync;
    vi.spyOn(sync, 'sync').mockImplementation(() => {
      throw new Error('patch exploded (test)');
    });
    let patches = 0;
    bystander.client.onStateChange(() => patches++);
    const tick = healthy.sim.tick;
    await sleep(1200);
    expect(patches).toBeGreaterThanOrEqual(10);
    expect(healthy.sim.tick - tick).toBeGreaterThan(100);
    const failures = logs.lines.filter((l) => l['msg'] === `room ${l['where']} failed`);
    expect(new Set(failures.map((l) => l['where']))).toEqual(new Set(['setTimestep', 'onBeforePatch']));
    // Rate-limited: two kinds of failure at 60 and 20 per second, a couple of lines in all.
    expect(failures.length).toBeLessThanOrEqual(4);
    expect(matchMaker.getLocalRoomById(broken.roomId)).toBe(broken);
    expect(victim.client.connection.isOpen).toBe(true);
  });
});
