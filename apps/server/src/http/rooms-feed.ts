import type { ServerResponse } from 'node:http';
import type { RoomListing } from '@decla-red/game-core';
import { asError, type Logger } from '../lifecycle/logger.js';

/**
 * The `/rooms/stream` server-sent events: one poller for every open stream (one matchmaker query
 * per interval however many watch), at most `maxStreams` open, all ended by {@link close}.
 */
export class RoomsFeed {
  private readonly streams = new Set<ServerResponse>();
  private timer: NodeJS.Timeout | undefined;
  private last: string | null = null;
  private polling: Promise<void> | null = null;
  private closed = false;

  constructor(
    private readonly query: () => Promise<RoomListing[]>,
    private readonly options: { intervalMs: number; maxStreams: number; logger: Logger },
  ) {}

  /** Open streams. */
  get size(): number {
    return this.streams.size;
  }

  /** Starts streaming to `res`; false (and nothing written) when the cap is reached or closed. */
  add(res: ServerResponse): boolean {
    if (this.closed || this.streams.size >= this.options.maxStreams) return false;
    res.writeHead(200, {
      'Content-Type': 'text/event-stream',
      'Cache-Control': 'no-cache',
      Connection: 'keep-alive',
      'Access-Control-Allow-Origin': '*',
    });
    this.streams.add(res);
    res.on('close', () => this.remove(res));
    if (this.last !== null) res.write(`event: rooms\ndata: ${this.last}\n\n`);
    else void this.poll();
    this.timer ??= setInterval(() => void this.poll(), this.options.intervalMs);
    return true;
  }

  /** Ends every stream and stops polling (server shutdown). */
  close(): void {
    this.closed = true;
    for (const res of this.streams) res.end();
    this.streams.clear();
    this.stop();
  }

  private remove(res: ServerResponse): void {
    this.streams.delete(res);
    if (this.streams.size === 0) {
      this.stop();
      // Nobody watches: the next stream starts from a fresh query.
      this.last = null;
    }
  }

  private stop(): void {
    clearInterval(this.timer);
    this.timer = undefined;
  }

  private poll(): Promise<void> {
    // A slow query is not stacked on: streams wait for the one in flight.
    this.polling ??= this.query()
      .then(
        (rooms) => {
          const body = JSON.stringify(rooms);
          const changed = body !== this.last;
          this.last = body;
          for (const res of this.streams)
            res.write(changed ? `event: rooms\ndata: ${body}\n\n` : ': keep-alive\n\n');
        },
        (error: unknown) => {
          this.options.logger.warn({ err: asError(error) }, 'rooms stream: listing failed');
          for (const res of this.streams) res.write(': listing unavailable\n\n');
        },
      )
      .finally(() => {
        this.polling = null;
      });
    return this.polling;
  }
}
