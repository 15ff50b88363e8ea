/** Matchmaking metadata of a game room: what the lobby listing shows. */
export interface RoomMetadata {
  /** Room name from the options. */
  name: string;
  /** Bots currently playing. */
  bots: number;
  /** Round number in the room's lifetime. */
  round: number;
  /** `'playing'` or `'ended'`. */
  phase: string;
  /** Leading team's score as a percentage of the score limit, 0–100 (decla.red's round progress). */
  roundProgress: number;
  /**
   * Humans in their reconnect window (tab closed or network lost, seat kept): the matchmaker still
   * counts them as clients; the lobby shows them apart ("1 reconnecting").
   */
  reconnecting: number;
}

/** Builds the metadata from scores; `roundProgress` is whole percent so it changes rarely. */
export function roomMetadata(input: {
  name: string;
  bots: number;
  round: number;
  phase: string;
  scores: readonly number[];
  scoreLimit: number;
  reconnecting?: number;
}): RoomMetadata {
  const leading = Math.max(0, ...input.scores);
  const roundProgress = Math.min(100, Math.floor((leading / input.scoreLimit) * 100));
  return {
    name: input.name,
    bots: input.bots,
    round: input.round,
    phase: input.phase,
    roundProgress,
    reconnecting: input.reconnecting ?? 0,
  };
}

/** True when two metadata objects differ (so the room persists the listing only on change). */
export function metadataChanged(a: RoomMetadata | undefined, b: RoomMetadata): boolean {
  return (
    !a ||
    a.name !== b.name ||
    a.bots !== b.bots ||
    a.round !== b.round ||
    a.phase !== b.phase ||
    a.roundProgress !== b.roundProgress ||
    a.reconnecting !== b.reconnecting
  );
}
