import type { Sample } from '@decla-red/game-core';
import type { GameStore, PlayerEntry, RoundInfo, SelfInfo } from '../store/game-store.js';

/** The fields of the schema's CharacterState this reads (structural, so tests need no Colyseus). */
export interface CharacterEntry {
  readonly id: string;
  readonly team: number;
  readonly alive: boolean;
  readonly health: number;
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
  readonly angle: number;
  readonly c0x: number;
  readonly c0y: number;
  readonly c1x: number;
  readonly c1y: number;
  readonly c2x: number;
  readonly c2y: number;
  readonly respawnIn: number;
}

/** A player as the state reader sees it: the scoreboard line. */
export type PlayerInfoEntry = PlayerEntry;

export interface RoundEntry {
  readonly number: number;
  readonly phase: string;
  readonly winner: number;
  readonly nextRoundIn: number;
  readonly scoreDecla: number;
  readonly scoreRed: number;
  readonly scoreLimit: number;
}

/** Interpolatable sample of a remote character; booleans as 0/1 (they step, never blend). */
export function characterSample(c: CharacterEntry): Sample {
  return {
    team: c.team,
    alive: c.alive ? 1 : 0,
    health: c.health,
    x: c.x,
    y: c.y,
    vx: c.vx,
    vy: c.vy,
    angle: c.angle,
    c0x: c.c0x,
    c0y: c.c0y,
    c1x: c.c1x,
    c1y: c.c1y,
    c2x: c.c2x,
    c2y: c.c2y,
  };
}

/** Fields of a sample that step instead of blending. */
export const STEP_KEYS = ['team', 'alive', 'health'] as const;

export function roundInfo(r: RoundEntry): RoundInfo {
  return {
    number: r.number,
    phase: r.phase === 'ended' ? 'ended' : 'playing',
    winner: r.winner,
    nextRoundIn: r.nextRoundIn,
    scores: [r.scoreDecla, r.scoreRed],
    scoreLimit: r.scoreLimit,
  };
}

export function sameRound(a: RoundInfo, b: RoundInfo): boolean {
  return (
    a.number === b.number &&
    a.phase === b.phase &&
    a.winner === b.winner &&
    a.nextRoundIn === b.nextRoundIn &&
    a.scores[0] === b.scores[0] &&
    a.scores[1] === b.scores[1] &&
    a.scoreLimit === b.scoreLimit
  );
}

export function sameSelf(a: SelfInfo, b: SelfInfo): boolean {
  return (
    a.id === b.id &&
    a.team === b.team &&
    a.alive === b.alive &&
    a.health === b.health &&
    a.respawnIn === b.respawnIn &&
    a.watching === b.watching
  );
}

/**
 * The players record for the store, reusing the previous object (and entries) when nothing changed,
 * so selectors see the same reference and the scoreboard does not re-render on every patch.
 */
export function playersRecord(
  previous: Readonly<Record<string, PlayerEntry>>,
  players: Iterable<PlayerInfoEntry>,
): Readonly<Record<string, PlayerEntry>> {
  const next: Record<string, PlayerEntry> = {};
  let changed = false;
  let count = 0;
  for (const p of players) {
    count++;
    const old = previous[p.id];
    if (
      old &&
      old.name === p.name &&
      old.team === p.team &&
      old.kills === p.kills &&
      old.deaths === p.deaths &&
      old.captures === p.captures &&
      old.ping === p.ping &&
      old.isBot === p.isBot
    ) {
      next[p.id] = old;
    } else {
      changed = true;
      const { id, name, team, isBot, kills, deaths, captures, ping } = p;
      next[p.id] = { id, name, team, isBot, kills, deaths, captures, ping };
    }
  }
  if (!changed && count === Object.keys(previous).length) return previous;
  return next;
}

/** What a patch tells the HUD (structural: the schema's `GameState` is one). */
export interface PatchSummary {
  readonly tickLoad: number;
  readonly round: RoundEntry;
  readonly players: { values(): Iterable<PlayerInfoEntry> };
}

/**
 * Publishes a patch to the store through its named actions, only what changed (the HUD's
 * selectors keep their references otherwise): server load, round, scoreboard lines, own status.
 */
export function publishPatch(
  store: GameStore,
  state: PatchSummary,
  self: Pick<CharacterEntry, 'team' | 'alive' | 'health' | 'respawnIn'> | undefined,
  selfId: string,
  team: number,
  killerId: string | null,
): void {
  const s = store.getState();
  s.netMeasured({ serverLoad: state.tickLoad });
  const nextRound = roundInfo(state.round);
  if (!sameRound(s.round, nextRound)) s.roundChanged(nextRound);
  const players = playersRecord(s.players, state.players.values());
  if (players !== s.players) s.playersChanged(players);
  const nextSelf = {
    id: selfId,
    team: self?.team ?? team,
    alive: self?.alive ?? false,
    health: self?.health ?? 0,
    respawnIn: self?.respawnIn ?? 0,
    watching: self?.alive ? null : killerId,
  };
  if (!sameSelf(s.self, nextSelf)) s.selfChanged(nextSelf);
}
