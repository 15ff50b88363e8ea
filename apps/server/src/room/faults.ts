import { asError, type Logger } from '../lifecycle/logger.js';

/**
 * Logs a room's failures without flooding: the first of each kind at once, then at most one line
 * every `intervalMs` with how many were suppressed. A simulation step that throws 200 times a
 * second stays one line every few seconds, and the room keeps running.
 */
export class FaultLog {
  private readonly last = new Map<string, { at: number; suppressed: number }>();

  constructor(
    private readonly logger: Logger,
    private readonly intervalMs = 5000,
    private readonly now: () => number = Date.now,
  ) {}

  /** Records one failure of `where` (a method name). */
  report(where: string, error: unknown): void {
    const t = this.now();
    const entry = this.last.get(where);
    if (entry && t - entry.at < this.intervalMs) {
      entry.suppressed++;
      return;
    }
    const suppressed = entry?.suppressed ?? 0;
    this.last.set(where, { at: t, suppressed: 0 });
    this.logger.error({ err: asError(error), where, suppressed }, `room ${where} failed`);
  }
}
