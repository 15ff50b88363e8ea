import { parseArgs } from 'node:util';
import { OPS_FLAGS, type OpsConfig, parseOpsConfig } from './ops-config.js';
import {
  ConfigError,
  checkNumber,
  type GameRoomOptions,
  type ResolvedRoomOptions,
  resolveRoomOptions,
} from './room-options.js';

/** Process-level configuration of the CLI server. */
export interface ServerConfig {
  /** TCP port; 0 picks a free one. */
  port: number;
  /** Interface to bind; 127.0.0.1 unless told otherwise. */
  host: string;
  /** Redis URL; when set, rooms are shared with other processes through RedisPresence + RedisDriver. */
  redisUrl: string | null;
  /**
   * Address clients use to reach this process when rooms are shared over Redis (`host:port` or
   * `host/path` behind a reverse proxy); null = the bound host and port.
   */
  publicAddress: string | null;
  /** Rooms created in this process at start so the lobby is never empty. */
  initialRooms: number;
  /** Options of every room this process hosts. */
  room: ResolvedRoomOptions;
  /** Logging, shutdown and abuse limits. */
  ops: OpsConfig;
}

interface FlagSpec {
  env: string;
  description: string;
  kind: 'number' | 'string' | 'boolean';
}

/** Every flag with its environment variable; `--flag value`, `--flag=value` or `ENV=value`. */
export const FLAGS: Readonly<Record<string, FlagSpec>> = {
  port: { env: 'PORT', kind: 'number', description: 'TCP port, 0 for a free one (default 3000)' },
  host: {
    env: 'HOST',
    kind: 'string',
    description: 'interface to bind (default 127.0.0.1; 0.0.0.0 for all)',
  },
  name: {
    env: 'SERVER_NAME',
    kind: 'string',
    description: 'room name in the lobby, 1–40 characters (default decla.red)',
  },
  'player-limit': { env: 'PLAYER_LIMIT', kind: 'number', description: 'humans per room, 1–256 (default 16)' },
  'bot-count': {
    env: 'BOT_COUNT',
    kind: 'number',
    description: 'bots fill rooms to this, 0–256 (default 16)',
  },
  seed: { env: 'SEED', kind: 'number', description: 'world seed, unsigned 32-bit (default random)' },
  'score-limit': {
    env: 'SCORE_LIMIT',
    kind: 'number',
    description: 'points to win a round, 1–1 000 000 (default 1000)',
  },
  'world-size': {
    env: 'WORLD_SIZE',
    kind: 'number',
    description:
      'world radius in units, 1000–50 000 (default 8000, growing with √ of the room size past 32 characters)',
  },
  'physics-rate': {
    env: 'PHYSICS_RATE',
    kind: 'number',
    description: 'physics steps per second, 20–500 (default 200)',
  },
  'patch-rate': {
    env: 'PATCH_RATE',
    kind: 'number',
    description: 'state patches per second, 1–60 (default 20)',
  },
  'reconnect-seconds': {
    env: 'RECONNECT_SECONDS',
    kind: 'number',
    description: 'seconds to rejoin and keep your character, 0–300 (default 20)',
  },
  rooms: { env: 'ROOMS', kind: 'number', description: 'rooms opened at start, 0–32 (default 1)' },
  'redis-url': {
    env: 'REDIS_URL',
    kind: 'string',
    description: 'redis://… to share matchmaking with other processes (default off)',
  },
  'public-address': {
    env: 'PUBLIC_ADDRESS',
    kind: 'string',
    description:
      'with --redis-url: host:port or host/path clients reach this process at (default the bound host:port)',
  },
  ...OPS_FLAGS,
};

const ROOM_KEYS: Readonly<Record<string, keyof GameRoomOptions>> = {
  name: 'name',
  'player-limit': 'playerLimit',
  'bot-count': 'botCount',
  seed: 'seed',
  'score-limit': 'scoreLimit',
  'world-size': 'worldSize',
  'physics-rate': 'physicsRate',
  'patch-rate': 'patchRate',
  'reconnect-seconds': 'reconnectSeconds',
};

/** Usage text for `--help`. */
export function usage(): string {
  const lines = Object.entries(FLAGS).map(
    ([flag, spec]) => `  --${flag.padEnd(24)} ${spec.env.padEnd(24)} ${spec.description}`,
  );
  return `usage: decla-red-server [flags]   (every flag also reads the environment variable beside it)\n${lines.join('\n')}`;
}

function toNumber(flag: string, raw: string, problems: string[]): number | undefined {
  const trimmed = raw.trim();
  const value = trimmed === '' ? Number.NaN : Number(trimmed);
  if (!Number.isFinite(value)) {
    problems.push(`--${flag} (${FLAGS[flag]?.env}) must be a number (got ${JSON.stringify(raw)})`);
    return undefined;
  }
  return value;
}

/**
 * Reads the configuration from command-line flags, falling back to environment variables, then to
 * defaults. Flags win over the environment.
 *
 * @throws {@link ConfigError} for unknown flags and every invalid value, all listed at once.
 * @example
 * ```ts
 * const config = parseServerConfig(process.argv.slice(2), process.env);
 * ```
 */
export function parseServerConfig(
  argv: readonly string[],
  env: Readonly<Record<string, string | undefined>>,
) {
  let values: Record<string, string | boolean | undefined>;
  try {
    const options = Object.fromEntries(
      Object.entries(FLAGS).map(([flag, spec]) => [
        flag,
        { type: spec.kind === 'boolean' ? ('boolean' as const) : ('string' as const) },
      ]),
    );
    // `pnpm run start -- --port 0` may hand the bare `--` through; it separates nothing here.
    const args = argv.filter((arg) => arg !== '--');
    values = parseArgs({ args, options, strict: true, allowPositionals: false }).values;
  } catch (error) {
    throw new ConfigError([`${(error as Error).message} (try --help)`]);
  }
  const raw = (flag: string): string | undefined => {
    const fromFlag = values[flag];
    if (typeof fromFlag === 'string') return fromFlag;
    if (fromFlag === true) return 'true';
    const fromEnv = env[FLAGS[flag]?.env ?? ''];
    return fromEnv === undefined || fromEnv === '' ? undefined : fromEnv;
  };
  const problems: string[] = [];
  const ops = parseOpsConfig(raw, problems);
  const room: GameRoomOptions = {};
  for (const [flag, key] of Object.entries(ROOM_KEYS)) {
    const value = raw(flag);
    if (value === undefined) continue;
    if (key === 'name') room.name = value;
    else {
      const n = toNumber(flag, value, problems);
      if (n !== undefined) room[key] = n;
    }
  }
  const port = raw('port') === undefined ? 3000 : toNumber('port', raw('port') ?? '', problems);
  const portProblem =
    port === undefined ? null : checkNumber('port', port, { min: 0, max: 65535, integer: true });
  if (portProblem) problems.push(portProblem);
  const rooms = raw('rooms') === undefined ? 1 : toNumber('rooms', raw('rooms') ?? '', problems);
  const roomsProblem =
    rooms === undefined ? null : checkNumber('rooms', rooms, { min: 0, max: 32, integer: true });
  if (roomsProblem) problems.push(roomsProblem);
  if (rooms !== undefined && rooms > ops.maxRooms) {
    problems.push(`--rooms (ROOMS) cannot exceed --max-rooms (MAX_ROOMS, ${ops.maxRooms}) (got ${rooms})`);
  }
  const host = raw('host') ?? '127.0.0.1';
  if (!/^[A-Za-z0-9.:-]+$/.test(host)) problems.push(`--host must be a host name or address (got ${host})`);
  const redisUrl = raw('redis-url') ?? null;
  if (redisUrl !== null && !/^rediss?:\/\/.+/.test(redisUrl)) {
    problems.push(`--redis-url (REDIS_URL) must start with redis:// or rediss:// (got ${redisUrl})`);
  }
  const publicAddress = raw('public-address') ?? null;
  // Colyseus prefixes it with the client's scheme, so it must be a bare host[:port][/path].
  if (publicAddress !== null && !/^[A-Za-z0-9.-]+(:\d{1,5})?(\/[\w./-]*)?$/.test(publicAddress)) {
    problems.push(
      `--public-address (PUBLIC_ADDRESS) must look like host:port or host/path (got ${publicAddress})`,
    );
  }
  let resolved: ResolvedRoomOptions | undefined;
  try {
    resolved = resolveRoomOptions(room);
  } catch (error) {
    if (!(error instanceof ConfigError)) throw error;
    // Name the flag and variable the user actually typed, not the option key.
    for (const problem of error.problems) {
      const entry = Object.entries(ROOM_KEYS).find(([, key]) => problem.startsWith(`${key} `));
      problems.push(
        entry ? `--${entry[0]} (${FLAGS[entry[0]]?.env})${problem.slice(entry[1].length)}` : problem,
      );
    }
  }
  if (problems.length > 0 || !resolved) throw new ConfigError(problems);
  return {
    port: port ?? 3000,
    host,
    redisUrl,
    publicAddress,
    initialRooms: rooms ?? 1,
    room: resolved,
    ops,
  } satisfies ServerConfig;
}
