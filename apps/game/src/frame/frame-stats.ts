import type { SimEvent } from '@decla-red/game-core';

/** How many frame intervals the stats keep (10 s at 60 fps). */
export const FRAME_TIMES_KEPT = 600;

/** A read-only copy of the client's frame statistics (see {@link FrameStats.view}). */
export interface FrameStatsView {
  /** Frames the game loop ran since the page opened. */
  readonly frames: number;
  /** Main-thread ms of the last frame's overlay, HUD and minimap work (after the session update). */
  readonly lastFrameMs: number;
  /** The last {@link FRAME_TIMES_KEPT} frame intervals, ms, oldest first. */
  readonly frameTimes: readonly number[];
  /** Shots the own character fired (predicted: counted when drawn), hits it took and landed. */
  readonly shotsFired: number;
  readonly hitsTaken: number;
  readonly hitsLanded: number;
  /** Frame-rate reports sent to the server's metrics. */
  readonly statsSent: number;
  /** Radiance cascades the world's last frame ran (0: direct lighting only; see the GI setting). */
  readonly giCascades: number;
}

/**
 * The client's frame statistics: one instance per page (in the services), written by the game
 * loop only, read as a {@link FrameStatsView} copy (by a HUD, the debug handle, the benchmark).
 * Frame intervals go into a fixed ring, so recording a frame allocates nothing.
 */
export class FrameStats {
  private frames = 0;
  private lastFrameMs = 0;
  private readonly times = new Float64Array(FRAME_TIMES_KEPT);
  private kept = 0;
  private shotsFired = 0;
  private hitsTaken = 0;
  private hitsLanded = 0;
  private statsSent = 0;
  private giCascades = 0;

  /** One frame: `intervalMs` since the last one, `workMs` of its own work, cascades the GPU ran. */
  recordFrame(intervalMs: number, workMs: number, giCascades: number): void {
    this.times[this.frames % FRAME_TIMES_KEPT] = intervalMs;
    this.frames++;
    this.kept = Math.min(FRAME_TIMES_KEPT, this.kept + 1);
    this.lastFrameMs = workMs;
    this.giCascades = giCascades;
  }

  /** Counts the own character's shots and hits among the room's `events`. */
  countEvents(events: readonly SimEvent[], selfId: string): void {
    for (const e of events) {
      if (e.type === 'shot' && e.shooterId === selfId) this.shotsFired++;
      if (e.type === 'hit' && e.targetId === selfId) this.hitsTaken++;
      if (e.type === 'hit' && e.shooterId === selfId) this.hitsLanded++;
    }
  }

  /** A frame-rate report went to the server. */
  reportSent(): void {
    this.statsSent++;
  }

  /** A copy of the statistics now (frame intervals oldest first). */
  view(): FrameStatsView {
    const frameTimes: number[] = [];
    for (let i = this.frames - this.kept; i < this.frames; i++) {
      frameTimes.push(this.times[i % FRAME_TIMES_KEPT] ?? 0);
    }
    return {
      frames: this.frames,
      lastFrameMs: this.lastFrameMs,
      frameTimes,
      shotsFired: this.shotsFired,
      hitsTaken: this.hitsTaken,
      hitsLanded: this.hitsLanded,
      statsSent: this.statsSent,
      giCascades: this.giCascades,
    };
  }
}
