import type { Simulation } from '@decla-red/game-core';
import type { GameMetrics } from '../metrics/metrics.js';
import { metadataChanged, type RoomMetadata, roomMetadata } from './metadata.js';

/**
 * The room's lobby listing and bot gauge: recomputed after joins, leaves and patches, written
 * (through `setMetadata`) only when something shown in the lobby changed.
 */
export class RoomListing {
  private last: RoomMetadata | undefined;
  private bots = 0;

  constructor(
    private readonly metrics: Pick<GameMetrics, 'bots'>,
    private readonly write: (next: RoomMetadata) => void,
  ) {}

  /**
   * Persists the listing when it changed; keeps the bot gauge in step. `reconnecting`: humans in
   * their reconnect window.
   */
  refresh(sim: Simulation, name: string, scoreLimit: number, reconnecting = 0): void {
    const bots = sim.characters.filter((c) => c.isBot).length;
    this.metrics.bots.inc(bots - this.bots);
    this.bots = bots;
    const next = roomMetadata({
      name,
      bots,
      round: sim.round.number,
      phase: sim.round.phase,
      scores: sim.scores,
      scoreLimit,
      reconnecting,
    });
    if (!metadataChanged(this.last, next)) return;
    this.last = next;
    this.write(next);
  }

  /** The room is going away: its bots leave the gauge. */
  release(): void {
    this.metrics.bots.dec(this.bots);
    this.bots = 0;
  }
}
