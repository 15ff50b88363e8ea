import { existsSync, readFileSync } from 'node:fs';
import { join as joinPath } from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { staticRoots } from '../src/http/static.js';
import { LatencyEstimate } from '../src/room/latency-estimate.js';
import { scoreboardPing, scoreboardPingDue } from '../src/room/scoreboard-ping.js';
import type { Session } from '../src/room/session.js';
import { createGameRoom, join, startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame({ botCount: 2, name: 'Test arena' });
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

async function text(path: string): Promise<string> {
  const response = await fetch(`${t.url}${path}`);
  expect(response.status).toBe(200);
  return response.text();
}

describe('HTTP endpoints', () => {
  it('lists rooms with name, players/limit and round progress, and reports health and state', async () => {
    const room = await createGameRoom();
    await join(t, room, { playerName: 'lister' });
    await until(() => room.metadata?.bots === 1, 2000, 'metadata');
    const rooms = JSON.parse(await text('/rooms')) as Array<Record<string, unknown>>;
    const listed = rooms.find((r) => r['roomId'] === room.roomId);
    expect(listed).toMatchObject({ name: 'Test arena', players: 1, playerLimit: 16, bots: 1, round: 1 });
    expect(listed?.['roundProgress']).toBeTypeOf('number');
    expect(JSON.parse(await text('/health'))).toMatchObject({ ok: true, name: 'Test arena' });
    expect(JSON.parse(await text('/state'))).toMatchObject({
      name: 'Test arena',
      players: 1,
      playerLimit: 16,
    });
  });

  it('streams listing updates as server-sent events', async () => {
    const controller = new AbortController();
    const response = await fetch(`${t.url}/rooms/stream`, { signal: controller.signal });
    expect(response.headers.get('content-type')).toContain('text/event-stream');
    const reader = response.body?.getReader();
    if (!reader) throw new Error('no body');
    const first = new TextDecoder().decode((await reader.read()).value);
    expect(first).toMatch(/^event: rooms\ndata: \[/);
    const room = await createGameRoom();
    await join(t, room, { playerName: 'streamed' });
    let seen = '';
    while (!seen.includes(room.roomId)) seen += new TextDecoder().decode((await reader.read()).value);
    controller.abort();
  });

  it('pushes the listing to LobbyRoom clients', async () => {
    const room = await createGameRoom();
    await join(t, room, { playerName: 'lobbyist' });
    const lobby = await t.colyseus.sdk.joinOrCreate('lobby');
    const rooms = (await lobby.waitForMessage('rooms')) as Array<{
      roomId: string;
      metadata?: { name?: string };
    }>;
    const listed = rooms.find((r) => r.roomId === room.roomId);
    expect(listed?.metadata?.name).toBe('Test arena');
    await lobby.leave();
  });

  it('exports Prometheus metrics, including client-reported frame rates', async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'fps' });
    a.client.send('clientStats', { fps: 57, distanceScale: 0.5, lightsScale: 1 });
    a.client.send('clientStats', { fps: 'fast', distanceScale: 0.5, lightsScale: 1 });
    await until(() => a.rejected.length > 0, 2000, 'rejected stats');
    const body = await text('/metrics');
    expect(body).toMatch(/^decla_rooms \d+/m);
    expect(body).toMatch(/^decla_clients [1-9]/m);
    expect(body).toMatch(/^decla_physics_step_seconds_count [1-9]/m);
    expect(body).toMatch(/^decla_sent_bytes_total\{kind="patch"\} [1-9]/m);
    expect(body).toMatch(/^decla_client_fps_bucket\{le="60"\} 1$/m);
    expect(body).toMatch(/^decla_client_fps_count 1$/m);
    expect(body).toMatch(/^decla_rejected_messages_total\{reason="invalid"\} [1-9]/m);
  });

  it("puts the server's measured round trip into the scoreboard line, not the client's report", async () => {
    const room = await createGameRoom();
    const a = await join(t, room, { playerName: 'pinger' });
    expect(room.state.players.get(a.client.sessionId)?.ping).toBe(0);
    const session = (room as unknown as { sessions: Map<string, Session> }).sessions.get(a.client.sessionId);
    if (!session) throw new Error('no session');
    await until(() => session.latency.samples > 0, 3000, 'a pong');
    // A client claiming 678 ms does not change its line: the server's own measurement does, within 2 s.
    a.client.send('clientStats', { fps: 60, distanceScale: 1, lightsScale: 1, ping: 678 });
    // Hold the estimate at 87.4 ms (later pongs on this host would pull it toward 1 ms).
    session.latency.add = () => undefined;
    session.latency.srtt = 87.4;
    await until(
      () => room.state.players.get(a.client.sessionId)?.ping === 87,
      3000,
      'measured ping in the state',
    );
    expect(session.ping).toBe(678);
    a.client.send('clientStats', { fps: 60, distanceScale: 1, lightsScale: 1, ping: -3 });
    await until(() => a.rejected.length > 0, 2000, 'refused negative ping');
    expect(scoreboardPing({ latency: session.latency, ping: 0 })).toBe(Math.round(session.latency.srtt));
    expect(scoreboardPing({ latency: new LatencyEstimate(), ping: 42.4 })).toBe(42);
    expect(scoreboardPingDue(0, 20) && scoreboardPingDue(40, 20) && !scoreboardPingDue(20, 20)).toBe(true);
  });

  it('serves the built game at /', async () => {
    // The unit tests run after the build (scripts/test-all.sh); a missing build is a failure here.
    const index = joinPath(staticRoots.game, 'index.html');
    expect(existsSync(index), `${index} is missing: run pnpm -r build first`).toBe(true);
    const response = await fetch(`${t.url}/`);
    expect(response.status).toBe(200);
    expect(response.headers.get('content-type')).toContain('text/html');
    const html = await response.text();
    expect(html).toBe(readFileSync(index, 'utf8'));
    expect(html).toContain('<title>decla.red</title>');
    expect(html).toMatch(/<script[^>]+src="[^"]+\.js"/);
  });
});
