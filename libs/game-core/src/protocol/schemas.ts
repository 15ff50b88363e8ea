import * as z from 'zod/mini';
import { NAME_MAX_LENGTH } from '../rules/constants.js';
import {
  type ClientStatsMessage,
  INPUT_REDUNDANCY,
  type InputFrame,
  type InputMessage,
  type JoinOptions,
  type ViewMessage,
} from './messages.js';

/*
 * Declared schemas (zod 4, the tree-shakable `zod/mini` build so the game client stays small) of
 * everything a client sends. They are Standard Schemas, so any host can hand them to Colyseus'
 * `onMessage(type, schema, handler)`; decla.red's own room calls them itself because Colyseus closes
 * a client on its first failed payload, where the room counts strikes that decay (see the server's
 * README, "message limits").
 */

/**
 * Characters a player name must not hold: controls (Cc), format characters (Cf: zero-width
 * spaces and joiners, bidi marks, embeddings, overrides and isolates, U+061C, U+FEFF, U+2060–2064,
 * tag characters U+E0000–E007F, soft hyphen), line and paragraph separators (U+2028/2029), lone
 * surrogates, and the Hangul fillers (letters that draw nothing: U+115F, U+1160, U+3164, U+FFA0).
 * Each would let a name be invisible, break a line in the HUD or reorder text around it.
 */
const INVISIBLE_OR_BREAKING = /[\p{Cc}\p{Cf}\p{Zl}\p{Zp}\p{Cs}\u115f\u1160\u3164\uffa0]/u;

/** Most combining marks allowed on one base character ("Zalgo" text draws over the HUD). */
export const NAME_MAX_STACKED_MARKS = 2;
const STACKED_MARKS = new RegExp(`\\p{M}{${NAME_MAX_STACKED_MARKS + 1},}`, 'u');

/**
 * A player name: trimmed and NFC-normalised, then 1–{@link NAME_MAX_LENGTH} code points, none of
 * them invisible or line-breaking, at most {@link NAME_MAX_STACKED_MARKS} combining marks in a row.
 */
export const PlayerNameSchema = z.string({ error: 'must be a string' }).check(
  z.trim(),
  z.normalize('NFC'),
  z.refine((name) => [...name].length >= 1 && [...name].length <= NAME_MAX_LENGTH, {
    error: `must be 1–${NAME_MAX_LENGTH} characters`,
    abort: true,
  }),
  z.refine((name) => !INVISIBLE_OR_BREAKING.test(name), {
    error: 'must not contain control, invisible or line-breaking characters',
    abort: true,
  }),
  z.refine((name) => !STACKED_MARKS.test(name), {
    error: `must not stack more than ${NAME_MAX_STACKED_MARKS} combining marks`,
  }),
);

/** A finite number in [min, max], with an error that names the range. */
function numberIn(min: number, max: number) {
  return z
    .number({ error: 'must be a finite number' })
    .check(
      z.gte(min, { error: `must be within [${min}, ${max}]` }),
      z.lte(max, { error: `must be within [${min}, ${max}]` }),
    );
}

/** Join options: only `playerName` is read; other keys are dropped. */
export const JoinOptionsSchema = z.object(
  { playerName: PlayerNameSchema, private: z.optional(z.boolean({ error: 'must be a boolean' })) },
  { error: 'join options must be an object with a playerName' },
) satisfies z.ZodMiniType<JoinOptions>;

/** {@link InputFrame}: extra keys are dropped, `seq` is floored, `viewTick` is optional. */
export const InputFrameSchema = z.object(
  {
    seq: numberIn(0, 0xffffffff).check(z.overwrite(Math.floor)),
    moveX: numberIn(-1, 1),
    moveY: numberIn(-1, 1),
    aimX: numberIn(-1e6, 1e6),
    aimY: numberIn(-1e6, 1e6),
    shoot: z.boolean({ error: 'must be a boolean' }),
    viewTick: z.optional(numberIn(0, 0xffffffff)),
    shot: z.optional(
      z
        .int({ error: 'must be a whole number' })
        .check(
          z.gte(1, { error: 'must be within [1, 4294967295]' }),
          z.lte(0xffffffff, { error: 'must be within [1, 4294967295]' }),
        ),
    ),
  },
  { error: 'input must be an object' },
) satisfies z.ZodMiniType<InputFrame>;

const InputFramesSchema = z.object(
  {
    frames: z
      .array(InputFrameSchema, { error: 'must be an array of input frames' })
      .check(
        z.minLength(1, { error: `must hold 1–${INPUT_REDUNDANCY} frames` }),
        z.maxLength(INPUT_REDUNDANCY, { error: `must hold 1–${INPUT_REDUNDANCY} frames` }),
      ),
  },
  { error: 'input must be an object' },
);

/** Passes a nested parse's issues on (path and message kept) from inside a transform. */
function relay(ctx: z.core.ParsePayload, issues: readonly z.core.$ZodIssue[], input: unknown): void {
  for (const { message, path } of issues) ctx.issues.push({ code: 'custom', message, path, input });
}

/**
 * {@link InputMessage}: 1–{@link INPUT_REDUNDANCY} frames; a lone frame (an object with `seq`
 * and no `frames`) is read as a one-frame message.
 */
export const InputMessageSchema = z.pipe(
  z.unknown(),
  z.transform((value, ctx): InputMessage => {
    const framed = typeof value === 'object' && value !== null && !Array.isArray(value) && 'frames' in value;
    if (framed) {
      const result = z.safeParse(InputFramesSchema, value);
      if (result.success) return result.data;
      relay(ctx, result.error.issues, value);
      return z.NEVER;
    }
    const result = z.safeParse(InputFrameSchema, value);
    if (result.success) return { frames: [result.data] };
    relay(ctx, result.error.issues, value);
    return z.NEVER;
  }),
) satisfies z.ZodMiniType<InputMessage, unknown>;

/** {@link ViewMessage}: world units, 1–100 000 each. */
export const ViewMessageSchema = z.object(
  { width: numberIn(1, 100_000), height: numberIn(1, 100_000) },
  { error: 'view must be an object' },
) satisfies z.ZodMiniType<ViewMessage>;

/** {@link ClientStatsMessage}: fps 0–1000, render scales 0–4, optional ping 0–10 000 ms. */
export const ClientStatsMessageSchema = z.object(
  {
    fps: numberIn(0, 1000),
    distanceScale: numberIn(0, 4),
    lightsScale: numberIn(0, 4),
    ping: z.optional(numberIn(0, 10_000)),
  },
  { error: 'clientStats must be an object' },
) satisfies z.ZodMiniType<ClientStatsMessage>;

/** The schema of every message a client may send, by message name. */
export const ClientMessageSchemas = {
  input: InputMessageSchema,
  view: ViewMessageSchema,
  clientStats: ClientStatsMessageSchema,
} as const;
