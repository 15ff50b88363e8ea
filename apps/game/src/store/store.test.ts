import { beforeEach, describe, expect, it } from 'vitest';
import { playersRecord, roundInfo, sameRound } from '../mirror/state-reader.js';
import { createGameStore } from './game-store.js';

describe('store', () => {
  beforeEach(() => localStorage.clear());

  it('remembers the name and the settings across page loads', () => {
    const first = createGameStore();
    first.getState().setName('Ada');
    first.getState().setSetting('music', false);
    first.getState().setSetting('gi', true);
    const second = createGameStore();
    expect(second.getState().name).toBe('Ada');
    expect(second.getState().settings).toEqual({ sound: true, music: false, vibration: true, gi: true });
    // GI is off unless asked for.
    localStorage.clear();
    expect(createGameStore().getState().settings.gi).toBe(false);
  });

  it('keeps the same players object while nothing changed, so selectors do not fire', () => {
    const entry = { id: 'a', name: 'Ann', team: 0, isBot: false, kills: 0, deaths: 0, captures: 0, ping: 0 };
    const first = playersRecord({}, [entry]);
    expect(playersRecord(first, [{ ...entry }])).toBe(first);
    const changed = playersRecord(first, [{ ...entry, kills: 1 }]);
    expect(changed).not.toBe(first);
    expect(changed['a']?.kills).toBe(1);
    expect(playersRecord(first, [{ ...entry, captures: 2 }])['a']?.captures).toBe(2);
    expect(playersRecord(first, [{ ...entry, ping: 80 }])).not.toBe(first);
    expect(playersRecord(first, [])).toEqual({});
  });

  it('compares rounds by value', () => {
    const r = {
      number: 2,
      phase: 'playing',
      winner: -1,
      nextRoundIn: 0,
      scoreDecla: 5,
      scoreRed: 7,
      scoreLimit: 50,
    };
    expect(sameRound(roundInfo(r), roundInfo({ ...r }))).toBe(true);
    expect(sameRound(roundInfo(r), roundInfo({ ...r, scoreRed: 8 }))).toBe(false);
    expect(roundInfo({ ...r, phase: 'weird' }).phase).toBe('playing');
  });

  it('adds "+1" pop-ups and prunes old ones', () => {
    const store = createGameStore();
    store.getState().addPopup('3', 1, 100);
    store.getState().addPopup('4', 0, 2000);
    store.getState().prunePopups(1000);
    expect(store.getState().popups.map((p) => p.planetId)).toEqual(['4']);
  });

  it('keeps the last five kills with the names and teams of that moment, and prunes old ones', () => {
    const store = createGameStore();
    const line = (id: string, team: number) => ({
      id,
      name: id,
      team,
      isBot: id.startsWith('bot'),
      kills: 0,
      deaths: 0,
      captures: 0,
      ping: 0,
    });
    store.getState().playersChanged({ me: line('me', 0), bot1: line('bot1', 1) });
    store.getState().killed('bot1', 'me', 'me', 100);
    expect(store.getState().killFeed[0]).toMatchObject({
      killer: { name: 'bot1', team: 1, isBot: true },
      victim: { name: 'me', team: 0, isBot: false },
      mine: true,
    });
    store.getState().killed('', 'bot1', 'me', 200);
    expect(store.getState().killFeed[1]).toMatchObject({ killer: null, mine: false });
    for (let i = 0; i < 6; i++) store.getState().killed('me', 'bot1', 'me', 300 + i);
    expect(store.getState().killFeed).toHaveLength(5);
    store.getState().pruneKillFeed(303);
    expect(store.getState().killFeed.map((k) => k.at)).toEqual([303, 304, 305]);
  });

  it('walks the connection lifecycle through named actions; leaving clears the game', () => {
    const store = createGameStore();
    const s = () => store.getState();
    s().joining();
    expect(s()).toMatchObject({ connection: 'connecting', lobbyMessage: null });
    s().joinFailed('Could not join: full');
    expect(s()).toMatchObject({ connection: 'idle', screen: 'lobby', lobbyMessage: 'Could not join: full' });
    s().joining();
    s().connected();
    s().joined(true);
    expect(s()).toMatchObject({ connection: 'connected', screen: 'game', privateRoom: true });
    // A friend who joined by code learns it from the server's welcome.
    s().joined(false);
    s().welcomed(true);
    expect(s().privateRoom).toBe(true);
    s().roundChanged({ ...s().round, number: 3 });
    s().selfChanged({ ...s().self, id: 'me', alive: true });
    s().killed('', 'me', 'me', 1);
    s().dropped();
    expect(s().connection).toBe('reconnecting');
    s().restarting();
    expect(s().connection).toBe('restarting');
    s().left('The server restarted');
    expect(s()).toMatchObject({
      screen: 'lobby',
      connection: 'idle',
      lobbyMessage: 'The server restarted',
      privateRoom: false,
      killFeed: [],
    });
    expect(s().round.number).toBe(1);
    expect(s().self.id).toBeNull();
  });
});
