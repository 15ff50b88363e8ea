import type { RoomListing } from '@decla-red/game-core';

export type { RoomListing };

function isListing(value: unknown): value is RoomListing {
  if (typeof value !== 'object' || value === null) return false;
  const v = value as Record<string, unknown>;
  return (
    typeof v['roomId'] === 'string' &&
    typeof v['players'] === 'number' &&
    typeof v['playerLimit'] === 'number'
  );
}

/** Parses a listing body, dropping malformed entries (the feed is untrusted input). */
export function parseListings(body: unknown): RoomListing[] {
  if (!Array.isArray(body)) return [];
  return body.filter(isListing).map((room) => ({
    roomId: room.roomId,
    processId: typeof room.processId === 'string' ? room.processId : '',
    name: typeof room.name === 'string' ? room.name : 'decla.red',
    players: room.players,
    playerLimit: room.playerLimit,
    reconnecting:
      typeof room.reconnecting === 'number' && room.reconnecting > 0 ? Math.floor(room.reconnecting) : 0,
    bots: typeof room.bots === 'number' ? room.bots : 0,
    round: typeof room.round === 'number' ? room.round : 1,
    phase: room.phase === 'ended' ? 'ended' : 'playing',
    roundProgress: typeof room.roundProgress === 'number' ? room.roundProgress : 0,
    locked: room.locked === true,
  }));
}

/** No seat left: connected players and those whose seat is kept for a reconnection fill the room. */
export function isFull(room: RoomListing): boolean {
  return room.locked || room.players + (room.reconnecting ?? 0) >= room.playerLimit;
}

/** Label of the round phase on a room card, e.g. "round 3 · 45 %" or "round 3 · ending". */
export function phaseLabel(room: RoomListing): string {
  return room.phase === 'ended'
    ? `round ${room.round} · ending`
    : `round ${room.round} · ${Math.round(room.roundProgress)} %`;
}

/**
 * Quick play's choice: the open room with the most humans (company is the point), ties to the one
 * whose round has furthest to go; null when every room is full, so the caller creates one.
 */
export function bestRoom(rooms: readonly RoomListing[]): RoomListing | null {
  let best: RoomListing | null = null;
  for (const room of rooms) {
    if (isFull(room)) continue;
    if (
      !best ||
      room.players > best.players ||
      (room.players === best.players && room.roundProgress < best.roundProgress)
    ) {
      best = room;
    }
  }
  return best;
}
