/**
 * Operating limits of a public server: logging, shutdown drain, abuse limits and metrics access.
 * Read by the CLI next to the room flags ({@link OPS_FLAGS} are part of `FLAGS`); `createGameServer`
 * takes the same object as {@link OpsConfig}.
 */
import { readFileSync } from 'node:fs';
import { LOG_LEVELS, type LogFormat, type LogLevel } from '../lifecycle/logger.js';
import { parseTrustProxy, type TrustProxy } from '../net/client-address.js';
import { checkNumber } from './room-options.js';

/** Limits and operations settings of one server process. */
export interface OpsConfig {
  /** pino level. @defaultValue `info` */
  logLevel: LogLevel;
  /** `json` lines, or `pretty` for a terminal; null = pretty when stdout is a TTY. */
  logFormat: LogFormat | null;
  /** Seconds SIGTERM/SIGINT waits for rooms to close before the process exits anyway. */
  drainSeconds: number;
  /** Game rooms this process hosts at most; joins that would need another one are refused. */
  maxRooms: number;
  /**
   * Of those, private rooms (opened by a player with `joinOrCreate` + `private: true`) at most, so
   * public play always keeps rooms; 0 turns private rooms off.
   */
  maxPrivateRooms: number;
  /**
   * Seats one address holds at most: open WebSockets plus seats reserved through matchmaking and
   * not yet used (IPv6 counted by /64).
   */
  maxSocketsPerIp: number;
  /** Matchmaking requests per second one address may make, sustained (a token bucket). */
  matchmakeRate: number;
  /** Matchmaking requests one address may make in a burst. */
  matchmakeBurst: number;
  /** Private rooms one address may have open at once. */
  maxPrivateRoomsPerIp: number;
  /** Open `/rooms/stream` connections of one address. */
  maxStreamsPerIp: number;
  /**
   * The proxies in front of the server: a hop count or addresses/CIDR ranges; the client address is
   * the right-most X-Forwarded-For hop that is not one of them. 0 = no proxy (the socket's peer).
   */
  trustProxy: TrustProxy;
  /** Seconds a reserved seat waits for its client to connect. */
  seatReservationSeconds: number;
  /** Open `/rooms/stream` (server-sent events) connections at most. */
  maxStreams: number;
  /** When set, `/metrics` needs `Authorization: Bearer <token>`. */
  metricsToken: string | null;
}

/** Defaults for a small public server (one machine, a few hundred players). */
export const DEFAULT_OPS_CONFIG: Readonly<OpsConfig> = {
  logLevel: 'info',
  logFormat: null,
  drainSeconds: 10,
  maxRooms: 16,
  maxPrivateRooms: 8,
  maxSocketsPerIp: 8,
  matchmakeRate: 2,
  matchmakeBurst: 10,
  maxPrivateRoomsPerIp: 2,
  maxStreamsPerIp: 4,
  trustProxy: 0,
  seatReservationSeconds: 5,
  maxStreams: 64,
  metricsToken: null,
};

interface OpsFlag {
  env: string;
  kind: 'number' | 'string' | 'boolean';
  description: string;
}

/** The flags of {@link OpsConfig} with their environment variables. */
export const OPS_FLAGS: Readonly<Record<string, OpsFlag>> = {
  'log-level': { env: 'LOG_LEVEL', kind: 'string', description: `${LOG_LEVELS.join('|')} (default info)` },
  'log-format': {
    env: 'LOG_FORMAT',
    kind: 'string',
    description: 'json|pretty (default pretty in a terminal, json otherwise)',
  },
  'drain-seconds': {
    env: 'DRAIN_SECONDS',
    kind: 'number',
    description: 'shutdown waits this long for rooms to close, 0–300 (default 10)',
  },
  'max-rooms': {
    env: 'MAX_ROOMS',
    kind: 'number',
    description: 'game rooms per process, 1–256 (default 16)',
  },
  'max-private-rooms': {
    env: 'MAX_PRIVATE_ROOMS',
    kind: 'number',
    description: 'of those, rooms players open privately, 0–256, 0 = off (default 8)',
  },
  'max-sockets-per-ip': {
    env: 'MAX_SOCKETS_PER_IP',
    kind: 'number',
    description: 'open WebSockets + reserved seats per address (IPv6: per /64), 1–1000 (default 8)',
  },
  'matchmake-rate': {
    env: 'MATCHMAKE_RATE',
    kind: 'number',
    description: 'matchmaking requests per second per address, 0.01–1000 (default 2; 429 past it)',
  },
  'matchmake-burst': {
    env: 'MATCHMAKE_BURST',
    kind: 'number',
    description: 'matchmaking requests per address in a burst, 1–10000 (default 10)',
  },
  'max-private-rooms-per-ip': {
    env: 'MAX_PRIVATE_ROOMS_PER_IP',
    kind: 'number',
    description: 'private rooms one address may have open, 0–256 (default 2)',
  },
  'max-streams-per-ip': {
    env: 'MAX_STREAMS_PER_IP',
    kind: 'number',
    description: 'open /rooms/stream connections per address, 0–10000 (default 4)',
  },
  'trust-proxy': {
    env: 'TRUST_PROXY',
    kind: 'string',
    description:
      'proxies in front: hop count (1) or addresses/CIDR list (10.0.0.0/8,127.0.0.1); the client is the right-most untrusted X-Forwarded-For hop (default 0, none)',
  },
  'seat-reservation-seconds': {
    env: 'SEAT_RESERVATION_SECONDS',
    kind: 'number',
    description: 'a reserved seat waits this long for its client, 1–60 (default 5)',
  },
  'max-streams': {
    env: 'MAX_STREAMS',
    kind: 'number',
    description: 'open /rooms/stream connections, 0–10000 (default 64)',
  },
  'metrics-token': {
    env: 'METRICS_TOKEN',
    kind: 'string',
    description:
      '/metrics needs "Authorization: Bearer <token>", 16+ visible ASCII characters; prefer the variable or --metrics-token-file, flags show in ps (default open)',
  },
  'metrics-token-file': {
    env: 'METRICS_TOKEN_FILE',
    kind: 'string',
    description: 'file holding the /metrics token, e.g. a mounted secret; wins over --metrics-token',
  },
};

const NUMBER_RULES = {
  'drain-seconds': { key: 'drainSeconds', min: 0, max: 300, integer: false },
  'max-rooms': { key: 'maxRooms', min: 1, max: 256, integer: true },
  'max-private-rooms': { key: 'maxPrivateRooms', min: 0, max: 256, integer: true },
  'max-sockets-per-ip': { key: 'maxSocketsPerIp', min: 1, max: 1000, integer: true },
  'matchmake-rate': { key: 'matchmakeRate', min: 0.01, max: 1000, integer: false },
  'matchmake-burst': { key: 'matchmakeBurst', min: 1, max: 10_000, integer: true },
  'max-private-rooms-per-ip': { key: 'maxPrivateRoomsPerIp', min: 0, max: 256, integer: true },
  'max-streams-per-ip': { key: 'maxStreamsPerIp', min: 0, max: 10_000, integer: true },
  'seat-reservation-seconds': { key: 'seatReservationSeconds', min: 1, max: 60, integer: false },
  'max-streams': { key: 'maxStreams', min: 0, max: 10_000, integer: true },
} as const;

/**
 * Reads the {@link OPS_FLAGS} through `raw` (flag value, else environment, else undefined) and
 * appends one sentence per bad value to `problems`.
 */
export function parseOpsConfig(raw: (flag: string) => string | undefined, problems: string[]): OpsConfig {
  const out: OpsConfig = { ...DEFAULT_OPS_CONFIG };
  const label = (flag: string) => `--${flag} (${OPS_FLAGS[flag]?.env})`;
  const level = raw('log-level');
  if (level !== undefined) {
    if ((LOG_LEVELS as readonly string[]).includes(level)) out.logLevel = level as LogLevel;
    else problems.push(`${label('log-level')} must be one of ${LOG_LEVELS.join(', ')} (got ${level})`);
  }
  const format = raw('log-format');
  if (format !== undefined) {
    if (format === 'json' || format === 'pretty') out.logFormat = format;
    else problems.push(`${label('log-format')} must be json or pretty (got ${format})`);
  }
  for (const [flag, rule] of Object.entries(NUMBER_RULES)) {
    const value = raw(flag);
    if (value === undefined) continue;
    const n = value.trim() === '' ? Number.NaN : Number(value);
    const problem = checkNumber(label(flag), n, rule);
    if (problem) problems.push(problem.replace('(got null)', `(got ${JSON.stringify(value)})`));
    else out[rule.key] = n;
  }
  const trust = raw('trust-proxy');
  if (trust !== undefined) {
    const parsed = parseTrustProxy(trust);
    if (typeof parsed === 'string')
      problems.push(`${label('trust-proxy')} ${parsed} (got ${JSON.stringify(trust)})`);
    else out.trustProxy = parsed;
  }
  const tokenFile = raw('metrics-token-file');
  let token = raw('metrics-token');
  if (tokenFile !== undefined) {
    try {
      // A mounted secret usually ends in a newline.
      token = readFileSync(tokenFile, 'utf8').trim();
    } catch (error) {
      problems.push(`${label('metrics-token-file')} cannot be read: ${(error as Error).message}`);
    }
  }
  if (token !== undefined) {
    if (token.length >= 16 && /^[\x21-\x7e]+$/.test(token)) out.metricsToken = token;
    else problems.push(`${label('metrics-token')} must be 16 or more visible ASCII characters`);
  }
  return out;
}
