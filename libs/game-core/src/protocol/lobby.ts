/** One room in the lobby listing, as the server's `GET /rooms` and `GET /rooms/stream` send it. */
export interface RoomListing {
  roomId: string;
  /** Process hosting the room; differs between rooms when several processes share Redis. */
  processId: string;
  name: string;
  /** Connected humans and the most the room takes. */
  players: number;
  playerLimit: number;
  /**
   * Humans in their reconnect window (their seat is kept; they count toward the limit but are not
   * playing); 0 when the server does not say.
   */
  reconnecting?: number;
  bots: number;
  round: number;
  phase: string;
  /** Leading team's score as a percentage of the score limit, 0–100. */
  roundProgress: number;
  locked: boolean;
}
