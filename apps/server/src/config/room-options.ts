/**
 * Options of one decla.red room and their validation. The CLI, `createGameServer` and anyone's own
 * `define('decla.red', GameRoom, options)` go through {@link resolveRoomOptions}, so bad values fail
 * with the same clear message everywhere.
 */

/** Options accepted by {@link GameRoom} (all optional; see {@link DEFAULT_ROOM_OPTIONS}). */
export interface GameRoomOptions {
  /** Name shown in the lobby. 1–40 letters, digits, spaces and simple punctuation. @defaultValue `'decla.red'` */
  name?: string;
  /** Human players per room (bots do not count). 1–256 (decla.red's production limit). @defaultValue `16` */
  playerLimit?: number;
  /** Bots fill the room up to this many characters; humans replace them. 0–256. @defaultValue `16` */
  botCount?: number;
  /** World seed of the first round (later rounds derive theirs). Unsigned 32-bit; random when absent. */
  seed?: number;
  /** Points a team needs to win the round. 1–1 000 000. @defaultValue `1000` */
  scoreLimit?: number;
  /**
   * Radius of the generated world, in world units. 1000–50 000. When absent it grows with the room:
   * {@link worldSizeFor}(max(playerLimit, botCount)), 8000 up to 32 characters.
   */
  worldSize?: number;
  /** Fixed physics steps per second. 20–500. @defaultValue `200` (decla.red's rate) */
  physicsRate?: number;
  /** State patches per second. 1–60. @defaultValue `20` */
  patchRate?: number;
  /** Seconds a dropped client may take to come back and keep its character. 0–300. @defaultValue `20` */
  reconnectSeconds?: number;
}

/**
 * Characters a lobby name may hold: letters and digits of any script with their combining marks,
 * spaces and a little punctuation; no control, format or line-breaking characters (so no
 * bidirectional overrides or invisible text in the lobby list).
 */
const LOBBY_NAME = /^[\p{L}\p{N}\p{M} .,:!?'()&+#/_-]+$/u;

/** Fully resolved room options. */
export type ResolvedRoomOptions = Required<GameRoomOptions>;

/** Defaults of {@link GameRoomOptions}, from decla.red's CLI where it had one. */
export const DEFAULT_ROOM_OPTIONS: Readonly<Omit<ResolvedRoomOptions, 'seed'>> = {
  name: 'decla.red',
  playerLimit: 16,
  botCount: 16,
  scoreLimit: 1000,
  worldSize: 8000,
  physicsRate: 200,
  patchRate: 20,
  reconnectSeconds: 20,
};

/** Characters a default-size world (8000) is made for; bigger rooms get a bigger world. */
export const CHARACTERS_PER_DEFAULT_WORLD = 32;

/**
 * Default world radius for a room of `characters`: 8000 up to 32, then growing with the square
 * root so the area per character (and so the density a client's view sees) stays decla.red's.
 * 256 characters get 22 627.
 */
export function worldSizeFor(characters: number): number {
  const n = Math.max(CHARACTERS_PER_DEFAULT_WORLD, Number.isFinite(characters) ? characters : 0);
  return Math.round(DEFAULT_ROOM_OPTIONS.worldSize * Math.sqrt(n / CHARACTERS_PER_DEFAULT_WORLD));
}

/** Thrown for invalid configuration; `problems` lists every bad field, one sentence each. */
export class ConfigError extends Error {
  readonly problems: readonly string[];
  constructor(problems: readonly string[]) {
    super(`decla.red server: invalid configuration:\n  - ${problems.join('\n  - ')}`);
    this.name = 'ConfigError';
    this.problems = problems;
  }
}

interface IntRule {
  min: number;
  max: number;
  integer: boolean;
}

/** Ranges of the numeric options; exported so the CLI help and README can quote them. */
export const ROOM_OPTION_RULES: Readonly<Record<Exclude<keyof GameRoomOptions, 'name'>, Readonly<IntRule>>> =
  {
    playerLimit: { min: 1, max: 256, integer: true },
    botCount: { min: 0, max: 256, integer: true },
    seed: { min: 0, max: 0xffffffff, integer: true },
    scoreLimit: { min: 1, max: 1_000_000, integer: true },
    worldSize: { min: 1000, max: 50_000, integer: false },
    physicsRate: { min: 20, max: 500, integer: true },
    patchRate: { min: 1, max: 60, integer: false },
    reconnectSeconds: { min: 0, max: 300, integer: false },
  };

/** Checks one numeric value against its rule; returns a problem sentence or null. */
export function checkNumber(key: string, value: unknown, rule: IntRule): string | null {
  if (typeof value !== 'number' || !Number.isFinite(value)) {
    return `${key} must be a finite number (got ${JSON.stringify(value)})`;
  }
  if (rule.integer && !Number.isInteger(value)) return `${key} must be an integer (got ${value})`;
  if (value < rule.min || value > rule.max) {
    return `${key} must be between ${rule.min} and ${rule.max} (got ${value})`;
  }
  return null;
}

/**
 * Validates and completes room options. Unknown keys are ignored because Colyseus merges client join
 * options into the same object; only the keys above are read.
 *
 * @throws {@link ConfigError} listing every invalid field.
 * @example
 * ```ts
 * const options = resolveRoomOptions({ botCount: 4, scoreLimit: 50 });
 * ```
 */
export function resolveRoomOptions(input: GameRoomOptions = {}, random = Math.random): ResolvedRoomOptions {
  const problems: string[] = [];
  const out: ResolvedRoomOptions = {
    ...DEFAULT_ROOM_OPTIONS,
    seed: Math.floor(random() * 0xffffffff),
  };
  if (input.name !== undefined) {
    if (typeof input.name !== 'string' || input.name.trim().length < 1 || input.name.length > 40) {
      problems.push(`name must be a string of 1–40 characters (got ${JSON.stringify(input.name)})`);
    } else if (!LOBBY_NAME.test(input.name) || /\p{M}{3}/u.test(input.name)) {
      problems.push(
        `name may hold letters, digits, spaces and . , : ! ? ' ( ) & + # / _ - only (got ${JSON.stringify(input.name)})`,
      );
    } else {
      out.name = input.name.trim();
    }
  }
  for (const key of Object.keys(ROOM_OPTION_RULES) as (keyof typeof ROOM_OPTION_RULES)[]) {
    const value = input[key];
    if (value === undefined) continue;
    const problem = checkNumber(key, value, ROOM_OPTION_RULES[key]);
    if (problem) problems.push(problem);
    else out[key] = value;
  }
  if (problems.length > 0) throw new ConfigError(problems);
  if (input.worldSize === undefined) out.worldSize = worldSizeFor(Math.max(out.playerLimit, out.botCount));
  return out;
}
