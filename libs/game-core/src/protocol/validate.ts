import { NAME_MAX_LENGTH } from '../rules/constants.js';
import type { ClientStatsMessage, InputMessage, JoinOptions, ViewMessage } from './messages.js';

/** Result of validating untrusted input: the cleaned value, or why it was refused. */
export type Validated<T> = { ok: true; value: T } | { ok: false; error: string };

const ok = <T>(value: T): Validated<T> => ({ ok: true, value });
const fail = <T>(error: string): Validated<T> => ({ ok: false, error });

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}

/** Reads a finite number in [min, max] from `record[key]`, or returns an error sentence. */
function numberIn(record: Record<string, unknown>, key: string, min: number, max: number): number | string {
  const value = record[key];
  if (typeof value !== 'number' || !Number.isFinite(value)) return `${key} must be a finite number`;
  if (value < min || value > max) return `${key} must be within [${min}, ${max}]`;
  return value;
}

/** Reads several numbers at once; the first problem wins. */
function numbers<K extends string>(
  record: Record<string, unknown>,
  ranges: Readonly<Record<K, readonly [number, number]>>,
): Record<K, number> | string {
  const out = {} as Record<K, number>;
  for (const key of Object.keys(ranges) as K[]) {
    const [min, max] = ranges[key];
    const value = numberIn(record, key, min, max);
    if (typeof value === 'string') return value;
    out[key] = value;
  }
  return out;
}

// Control and format characters (including bidi overrides) would let a name draw over the HUD.
// biome-ignore lint/suspicious/noControlCharactersInRegex: matching them is the point
const FORBIDDEN_IN_NAME = /[\u0000-\u001f\u007f-\u009f\u200b-\u200f\u202a-\u202e\u2066-\u2069]/u;

/**
 * Validates a player name: a string of 1–20 characters after trimming, no control characters.
 *
 * @example
 * ```ts
 * validateName('  Ada ') // { ok: true, value: 'Ada' }
 * ```
 */
export function validateName(name: unknown): Validated<string> {
  if (typeof name !== 'string') return fail('name must be a string');
  const trimmed = name.trim();
  const length = [...trimmed].length;
  if (length < 1 || length > NAME_MAX_LENGTH) return fail(`name must be 1–${NAME_MAX_LENGTH} characters`);
  if (FORBIDDEN_IN_NAME.test(trimmed)) return fail('name must not contain control characters');
  return ok(trimmed);
}

/** Validates join options; only `playerName` is read. */
export function validateJoinOptions(options: unknown): Validated<JoinOptions> {
  if (!isRecord(options)) return fail('join options must be an object with a playerName');
  const name = validateName(options['playerName']);
  return name.ok ? ok({ playerName: name.value }) : fail(`playerName: ${name.error}`);
}

/** Validates an {@link InputMessage}; extra keys are ignored. */
export function validateInput(message: unknown): Validated<InputMessage> {
  if (!isRecord(message)) return fail('input must be an object');
  const values = numbers(message, {
    seq: [0, 0xffffffff],
    moveX: [-1, 1],
    moveY: [-1, 1],
    aimX: [-1e6, 1e6],
    aimY: [-1e6, 1e6],
  });
  if (typeof values === 'string') return fail(values);
  if (typeof message['shoot'] !== 'boolean') return fail('shoot must be a boolean');
  return ok({ ...values, seq: Math.floor(values.seq), shoot: message['shoot'] });
}

/** Validates a {@link ViewMessage}. */
export function validateView(message: unknown): Validated<ViewMessage> {
  if (!isRecord(message)) return fail('view must be an object');
  const values = numbers(message, { width: [1, 100_000], height: [1, 100_000] });
  return typeof values === 'string' ? fail(values) : ok(values);
}

/** Validates a {@link ClientStatsMessage}. */
export function validateClientStats(message: unknown): Validated<ClientStatsMessage> {
  if (!isRecord(message)) return fail('clientStats must be an object');
  const values = numbers(message, { fps: [0, 1000], distanceScale: [0, 4], lightsScale: [0, 4] });
  return typeof values === 'string' ? fail(values) : ok(values);
}
