import { Writable } from 'node:stream';
import { createLogger, type Logger, setServerLogger } from '../src/lifecycle/logger.js';

/** A JSON logger whose lines land in `lines` (parsed), installed as the process-wide logger. */
export function captureLogs(): { logger: Logger; lines: Array<Record<string, unknown>> } {
  const lines: Array<Record<string, unknown>> = [];
  const destination = new Writable({
    write(chunk, _encoding, done) {
      for (const line of String(chunk).split('\n')) if (line.trim()) lines.push(JSON.parse(line));
      done();
    },
  });
  const logger = createLogger({ level: 'debug', format: 'json', destination });
  setServerLogger(logger);
  return { logger, lines };
}

/** Records every unhandled rejection and uncaught exception while installed. */
export function watchFaults(): { faults: unknown[]; stop: () => void } {
  const faults: unknown[] = [];
  const record = (error: unknown) => faults.push(error);
  process.on('unhandledRejection', record);
  process.on('uncaughtException', record);
  return {
    faults,
    stop: () => {
      process.off('unhandledRejection', record);
      process.off('uncaughtException', record);
    },
  };
}
