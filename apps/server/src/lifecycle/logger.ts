import { type Logger, type LoggerOptions, pino } from 'pino';
import pretty from 'pino-pretty';

export type { Logger };

/** Log levels accepted by `--log-level`. */
export const LOG_LEVELS = ['fatal', 'error', 'warn', 'info', 'debug', 'trace', 'silent'] as const;
export type LogLevel = (typeof LOG_LEVELS)[number];
/** `json`: one JSON object a line (for log collectors); `pretty`: coloured lines for a terminal. */
export type LogFormat = 'json' | 'pretty';

/** Options of {@link createLogger}. */
export interface LogOptions {
  level?: LogLevel;
  /** @defaultValue `pretty` when stdout is a terminal, else `json` */
  format?: LogFormat;
  /** Where JSON lines go. @defaultValue stdout */
  destination?: NodeJS.WritableStream;
}

/** Builds the server's pino logger: JSON lines, or pino-pretty's readable lines in a terminal. */
export function createLogger(options: LogOptions = {}): Logger {
  const format = options.format ?? (process.stdout.isTTY ? 'pretty' : 'json');
  const config: LoggerOptions = {
    level: options.level ?? 'info',
    base: { pid: process.pid },
    // Error objects keep message, type and stack; nothing else is serialised specially.
    serializers: { err: pino.stdSerializers.err },
  };
  if (format === 'pretty') {
    // In-process stream (not a worker transport) so the last lines before exit are never lost.
    return pino(config, pretty({ colorize: true, sync: true, translateTime: 'HH:MM:ss.l' }));
  }
  return pino(config, (options.destination ?? process.stdout) as pino.DestinationStream);
}

let shared: Logger | undefined;

/**
 * The logger rooms and routes write to. Until {@link setServerLogger} is called it is a JSON logger
 * at `LOG_LEVEL` (default `info`), so a room hosted in anyone's server logs something sensible.
 */
export function serverLogger(): Logger {
  shared ??= createLogger({
    level: (LOG_LEVELS as readonly string[]).includes(process.env['LOG_LEVEL'] ?? '')
      ? (process.env['LOG_LEVEL'] as LogLevel)
      : 'info',
    format: 'json',
  });
  return shared;
}

/** Replaces the process-wide logger (the CLI does, from its flags). */
export function setServerLogger(logger: Logger): void {
  shared = logger;
}

/** An `Error`-like value as something pino's `err` serialiser shows well. */
export function asError(value: unknown): Error {
  return value instanceof Error ? value : new Error(String(value));
}

/** Colyseus' logger interface, written to pino (its messages are plain strings and stacks). */
export function colyseusLogger(logger: Logger) {
  const child = logger.child({ component: 'colyseus' });
  const line = (args: unknown[]) => args.map((a) => (typeof a === 'string' ? a : String(a))).join(' ');
  return {
    debug: (...args: unknown[]) => child.debug(line(args)),
    info: (...args: unknown[]) => child.info(line(args)),
    trace: (...args: unknown[]) => child.trace(line(args)),
    warn: (...args: unknown[]) => child.warn(line(args)),
    error: (...args: unknown[]) => child.error(line(args)),
  };
}
