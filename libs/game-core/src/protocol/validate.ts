import * as z from 'zod/mini';
import {
  ClientMessage,
  type ClientMessageName,
  type ClientPayload,
  type ClientStatsMessage,
  type InputMessage,
  type JoinOptions,
  type ViewMessage,
} from './messages.js';
import {
  ClientStatsMessageSchema,
  InputMessageSchema,
  JoinOptionsSchema,
  PlayerNameSchema,
  ViewMessageSchema,
} from './schemas.js';

/** Result of validating untrusted input: the cleaned value, or why it was refused. */
export type Validated<T> = { ok: true; value: T } | { ok: false; error: string };

/**
 * Runs `schema` on untrusted `value`; the error is the first issue as one sentence that names the
 * field (`"moveX must be a finite number"`), or the issue alone at the top level.
 */
export function validateWith<T>(schema: z.ZodMiniType<T>, value: unknown, label?: string): Validated<T> {
  const result = z.safeParse(schema, value);
  if (result.success) return { ok: true, value: result.data };
  const issue = result.error.issues[0];
  const path = issue?.path.map(String).join('.') || label;
  const message = issue?.message ?? 'is invalid';
  return { ok: false, error: path ? `${path} ${message}` : message };
}

/**
 * Validates a player name with {@link PlayerNameSchema}: 1–20 characters after trimming, nothing
 * invisible or line-breaking, at most 2 stacked combining marks.
 *
 * @example
 * ```ts
 * validateName('  Ada ') // { ok: true, value: 'Ada' }
 * ```
 */
export function validateName(name: unknown): Validated<string> {
  return validateWith(PlayerNameSchema, name, 'name');
}

/** Validates join options with {@link JoinOptionsSchema}; only `playerName` is read. */
export function validateJoinOptions(options: unknown): Validated<JoinOptions> {
  return validateWith(JoinOptionsSchema, options);
}

/** Validates an {@link InputMessage} with {@link InputMessageSchema}; extra keys are dropped. */
export function validateInput(message: unknown): Validated<InputMessage> {
  return validateWith(InputMessageSchema, message);
}

/** Validates a {@link ViewMessage} with {@link ViewMessageSchema}. */
export function validateView(message: unknown): Validated<ViewMessage> {
  return validateWith(ViewMessageSchema, message);
}

/** Validates a {@link ClientStatsMessage} with {@link ClientStatsMessageSchema}. */
export function validateClientStats(message: unknown): Validated<ClientStatsMessage> {
  return validateWith(ClientStatsMessageSchema, message);
}

/**
 * Validates a client message of type `type` by its schema: the {@link ClientPayload} to queue, or
 * why it was refused.
 *
 * @example
 * ```ts
 * validateClientMessage('view', { width: 1920, height: 1080 }) // { ok: true, value: { type: 'view', value: … } }
 * ```
 */
export function validateClientMessage(type: ClientMessageName, message: unknown): Validated<ClientPayload> {
  if (type === ClientMessage.input) {
    const input = validateInput(message);
    return input.ok ? { ok: true, value: { type, value: input.value } } : input;
  }
  if (type === ClientMessage.view) {
    const view = validateView(message);
    return view.ok ? { ok: true, value: { type, value: view.value } } : view;
  }
  const stats = validateClientStats(message);
  return stats.ok ? { ok: true, value: { type, value: stats.value } } : stats;
}
