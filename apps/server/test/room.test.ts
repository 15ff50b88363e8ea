import { ROOM_NAME, TEAM_DECLA, TEAM_RED } from '@decla-red/game-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import {
  createGameRoom,
  emptySpot,
  join,
  place,
  planetTop,
  startTestGame,
  type TestGame,
  until,
} from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame(
    { botCount: 4 },
    { 'no-bots': { botCount: 0 }, 'short-round': { botCount: 0, scoreLimit: 1 } },
  );
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

describe('GameRoom', () => {
  it('lets a player join, replacing a bot, and tells it who it is', async () => {
    const room = await createGameRoom(ROOM_NAME);
    expect(room.sim.characters.filter((c) => c.isBot)).toHaveLength(4);
    const { client, welcome: welcomed } = await join(t, room, { playerName: '  Ada ' });
    const welcome = await welcomed;
    expect(welcome.characterId).toBe(client.sessionId);
    expect(welcome.patchRate).toBe(20);
    await until(() => client.state.players?.get(client.sessionId) !== undefined, 3000, 'player info');
    const me = client.state.players.get(client.sessionId);
    expect(me?.name).toBe('Ada');
    expect(me?.isBot).toBe(false);
    // botCount 4 keeps max(0, 4 − humans) bots: one human replaced one bot.
    expect(room.sim.characters.filter((c) => c.isBot)).toHaveLength(3);
    expect(client.state.characters.get(client.sessionId)).toBeDefined();
    expect(room.metadata.name).toBe('decla.red');
  });

  it('refuses a join without a valid name', async () => {
    // A failed join leaves the room empty, which disposes it: one room per attempt.
    const empty = await createGameRoom(ROOM_NAME);
    await expect(t.colyseus.connectTo(empty, { playerName: '' })).rejects.toThrow(/playerName/);
    const long = await createGameRoom(ROOM_NAME);
    await expect(t.colyseus.connectTo(long, { playerName: 'x'.repeat(21) })).rejects.toThrow(/1–20/);
    const missing = await createGameRoom(ROOM_NAME);
    await expect(t.colyseus.connectTo(missing, {})).rejects.toThrow(/playerName/);
  });

  it('carries a shot through to damage', async () => {
    const room = await createGameRoom('no-bots');
    const { client: a } = await join(t, room, { playerName: 'shooter' });
    const { client: b, events: heard } = await join(t, room, { playerName: 'target' });
    expect(room.sim.character(a.sessionId)?.team).toBe(TEAM_DECLA);
    expect(room.sim.character(b.sessionId)?.team).toBe(TEAM_RED);
    const spot = emptySpot(room.sim);
    place(room.sim, a.sessionId, spot.x, spot.y);
    place(room.sim, b.sessionId, spot.x + 400, spot.y);
    a.send('input', { seq: 1, moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: true });
    await until(() => heard.some((e) => e.type === 'hit'), 5000, 'a hit event');
    const hit = heard.find((e) => e.type === 'hit');
    expect(hit).toMatchObject({ shooterId: a.sessionId, targetId: b.sessionId });
    await until(() => (b.state.characters.get(b.sessionId)?.health ?? 100) < 100, 2000, 'damage in state');
    expect(room.sim.character(b.sessionId)?.health).toBeLessThan(100);
    // Energy is private: each client holds only its own entry, and the shot cost some.
    await until(() => a.state.self.get(a.sessionId) !== undefined, 1000, 'own energy');
    expect([...a.state.self.keys()]).toEqual([a.sessionId]);
    expect([...b.state.self.keys()]).toEqual([b.sessionId]);
  });

  it('scores conquest: standing on a planet takes it over and earns points', async () => {
    const room = await createGameRoom('no-bots');
    const { client: a, events: heard } = await join(t, room, { playerName: 'conqueror' });
    const planet = room.sim.world.planets[0];
    if (!planet) throw new Error('world without planets');
    const top = planetTop(planet);
    place(room.sim, a.sessionId, top.x, top.y + 25);
    await until(() => heard.some((e) => e.type === 'captured'), 5000, 'capture');
    expect(heard.find((e) => e.type === 'captured')).toMatchObject({ planetId: planet.id, team: TEAM_DECLA });
    await until(() => (a.state.round?.scoreDecla ?? 0) > 0, 4000, 'a point');
    expect(a.state.planets.get(String(planet.id))?.ownership).toBeLessThan(0.4);
    expect(heard.some((e) => e.type === 'point')).toBe(true);
  });

  it('ends the round at the score limit and starts a new world in the same room', async () => {
    const room = await createGameRoom('short-round');
    const { client: a, events: heard } = await join(t, room, { playerName: 'winner' });
    const firstSeed = room.sim.round.seed;
    const planet = room.sim.world.planets[0];
    if (!planet) throw new Error('world without planets');
    const top = planetTop(planet);
    place(room.sim, a.sessionId, top.x, top.y + 25);
    await until(() => heard.some((e) => e.type === 'roundEnd'), 8000, 'round end');
    await until(() => a.state.round.phase === 'ended', 1000, 'ended phase');
    expect(a.state.round.winner).toBe(TEAM_DECLA);
    await until(() => heard.some((e) => e.type === 'roundStart'), 9000, 'next round');
    await until(() => a.state.round.number === 2 && a.state.round.phase === 'playing', 1000, 'round 2');
    expect(a.state.round.seed).not.toBe(firstSeed);
    expect(a.state.round.scoreDecla).toBe(0);
    expect(room.roomId).toBe(a.roomId);
    const planetX = [...a.state.planets.values()].map((p) => p.x);
    const worldX = room.sim.world.planets.map((p) => Math.fround(p.x));
    for (const x of planetX) expect(worldX).toContain(x);
  }, 25_000);

  it('keeps character, team and score through a reconnection', async () => {
    const room = await createGameRoom('no-bots');
    await t.colyseus.connectTo(room, { playerName: 'other' });
    const a = await t.colyseus.connectTo(room, { playerName: 'flaky' });
    const team = room.sim.character(a.sessionId)?.team;
    const ch = room.sim.byId.get(a.sessionId);
    if (!ch) throw new Error('no character');
    ch.kills = 3;
    ch.deaths = 1;
    // The score reaches the schema at the next patch; drop only once it has, so the test is about
    // what survives the reconnection rather than about patch timing.
    await until(() => room.state.players.get(a.sessionId)?.kills === 3, 3000, 'score synced');
    const token = a.reconnectionToken;
    a.reconnection.enabled = false;
    a.connection.close(3000, 'network lost');
    await until(() => room.state.players.get(a.sessionId)?.connected === false, 3000, 'drop noticed');
    expect(room.sim.character(a.sessionId)).toBeDefined();
    const back = await t.colyseus.sdk.reconnect(token);
    expect(back.sessionId).toBe(a.sessionId);
    await until(() => back.state.players?.get(a.sessionId)?.connected === true, 3000, 'reconnected');
    expect(back.state.players.get(a.sessionId)).toMatchObject({ kills: 3, deaths: 1, team });
    expect(back.state.characters.get(a.sessionId)).toBeDefined();
    expect(room.sim.characters.filter((c) => !c.isBot)).toHaveLength(2);
  });
});
