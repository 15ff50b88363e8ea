import { describe, expect, it } from 'vitest';
import { bestRoom, isFull, parseListings, phaseLabel } from './rooms.js';
import { resolveServerUrl } from './server-url.js';

const room = (roomId: string, players: number, playerLimit = 16, roundProgress = 0) => ({
  roomId,
  processId: 'p1',
  name: roomId,
  players,
  playerLimit,
  bots: 0,
  round: 1,
  phase: 'playing',
  roundProgress,
  locked: false,
});

describe('lobby', () => {
  it('quick play picks the fullest open room and skips full ones', () => {
    expect(bestRoom([room('a', 2), room('b', 16), room('c', 5)])?.roomId).toBe('c');
    expect(bestRoom([room('a', 3, 16, 80), room('b', 3, 16, 10)])?.roomId).toBe('b');
    expect(bestRoom([room('a', 4, 4)])).toBeNull();
  });

  it('parses listings defensively', () => {
    const parsed = parseListings([room('a', 1), { nonsense: true }, 3]);
    expect(parsed.map((r) => r.roomId)).toEqual(['a']);
    expect(parseListings('nope')).toEqual([]);
    // Players in their reconnect window come apart from the connected ones, and still take a seat.
    expect(parseListings([room('a', 1)])[0]?.reconnecting).toBe(0);
    const away = parseListings([{ ...room('b', 1, 2), reconnecting: 1 }])[0];
    expect(away?.reconnecting).toBe(1);
    expect(away && isFull(away)).toBe(true);
    expect(bestRoom(parseListings([{ ...room('b', 1, 2), reconnecting: 1 }]))).toBeNull();
    expect(phaseLabel({ ...room('a', 1, 16, 45.2), round: 3 })).toBe('round 3 · 45 %');
    expect(phaseLabel({ ...room('a', 1), phase: 'ended' })).toBe('round 1 · ending');
  });

  it('finds the server from ?server=, then the dev variable, then the page origin', () => {
    expect(resolveServerUrl('http://x:1/?server=http://y:2/', 'http://z:3')).toBe('http://y:2');
    expect(resolveServerUrl('http://x:1/', 'http://z:3')).toBe('http://z:3');
    expect(resolveServerUrl('http://x:1/play', undefined)).toBe('http://x:1');
  });
});
