import { INPUT_HZ } from '@decla-red/game-core';

/*
 * Message limits of one client, in three layers (see the README's "message limits"):
 * 1. Colyseus' `maxMessagesPerSecond` ({@link MAX_MESSAGES_PER_SECOND}) closes a socket (4002) that
 *    floods beyond anything an honest client sends, before a message is even decoded.
 * 2. Valid messages over their type's budget ({@link MESSAGE_BUDGETS}) are dropped without a strike;
 *    the newest of them is kept and queued once the budget refills, so the last state wins.
 * 3. Invalid messages (failed schema, unknown type) are strikes in a leaky bucket
 *    ({@link STRIKE_LIMIT}): a client is closed (4002) only while it keeps sending them faster
 *    than they are forgiven.
 */

/**
 * Colyseus' hard per-client message cap (per second of the room clock). An honest client sends
 * {@link INPUT_HZ} inputs plus a debounced `view`; a third-party client sending input on every
 * frame of a 240 Hz display while dragging a window edge sends about 240 + 133 (`view` per frame)
 * ≈ 375 a second. 600 lets that through with 60 % to spare for timer bunching under load.
 */
export const MAX_MESSAGES_PER_SECOND = 600;

/**
 * Token bucket: a burst of `burst` messages, refilled at `perSecond`.
 */
export class TokenBucket {
  private tokens: number;
  private last: number;

  constructor(
    private readonly perSecond: number,
    private readonly burst: number,
    now: number,
  ) {
    this.tokens = burst;
    this.last = now;
  }

  /** Takes one token at time `now` (ms); false when the budget is spent. */
  take(now: number): boolean {
    const elapsed = Math.max(0, now - this.last);
    this.last = Math.max(this.last, now);
    this.tokens = Math.min(this.burst, this.tokens + (elapsed / 1000) * this.perSecond);
    if (this.tokens < 1) return false;
    this.tokens -= 1;
    return true;
  }
}

/**
 * Leaky bucket of strikes: each invalid message adds one, {@link decayPerSecond} leak out every
 * second; over `capacity` the client is dropped.
 */
export class StrikeMeter {
  private level = 0;
  private last = Number.NEGATIVE_INFINITY;

  constructor(
    readonly capacity: number,
    readonly decayPerSecond: number,
  ) {}

  /** Adds a strike at `now` (ms); true when the level is now over capacity. */
  add(now: number): boolean {
    this.level = this.current(now) + 1;
    this.last = Math.max(this.last, now);
    return this.level > this.capacity;
  }

  /** Strikes still held at `now` (ms), after decay. */
  current(now: number): number {
    if (this.level === 0) return 0;
    const elapsed = Math.max(0, now - this.last);
    return Math.max(0, this.level - (elapsed / 1000) * this.decayPerSecond);
  }
}

/** Budgets of valid messages per type: sustained rate and burst. */
export const MESSAGE_BUDGETS = {
  // 1.5× what the game client sends (one message per input step); a dropped one costs nothing, the
  // next repeats its frames, and the room plays at most one frame per input step anyway.
  input: { perSecond: INPUT_HZ * 1.5, burst: 20 },
  // The game client debounces resizes; a few a second covers a window snapping between sizes.
  view: { perSecond: 4, burst: 8 },
  // Reported every 15 s; allow a little slack for a reconnecting client.
  clientStats: { perSecond: 1 / 10, burst: 3 },
} as const;

/** A message type with a budget. */
export type BudgetedType = keyof typeof MESSAGE_BUDGETS;

/**
 * Strike policy: 100 invalid messages in a burst close the connection; 5 a second are forgiven,
 * so a client with an occasional bad message (a bug, a version skew) is never dropped for it.
 */
export const STRIKE_LIMIT = { capacity: 100, decayPerSecond: 5 } as const;

/**
 * Limits of one client: a bucket per message type, the strikes, and the newest over-budget
 * message of each type, held back as data (a validated message; the inbox applies it).
 */
export class ClientLimits<M extends { readonly type: BudgetedType } = { readonly type: BudgetedType }> {
  readonly strikes = new StrikeMeter(STRIKE_LIMIT.capacity, STRIKE_LIMIT.decayPerSecond);
  /** Set when the room closed the client for strikes; frames still in flight are then ignored. */
  closed = false;
  private readonly buckets = new Map<BudgetedType, TokenBucket>();
  private readonly deferred = new Map<BudgetedType, M>();

  /**
   * True when a valid `message` fits its type's budget at `now` (any older deferred one of its
   * type is dropped: this one is newer); otherwise it becomes the type's deferred message and
   * false is returned.
   */
  admit(message: M, now: number): boolean {
    if (this.bucket(message.type, now).take(now)) {
      this.deferred.delete(message.type);
      return true;
    }
    this.deferred.set(message.type, message);
    return false;
  }

  /** Moves each deferred message whose budget has refilled by `now` onto `queue`. */
  release(now: number, queue: M[]): void {
    for (const [type, message] of this.deferred) {
      if (!this.bucket(type, now).take(now)) continue;
      this.deferred.delete(type);
      queue.push(message);
    }
  }

  /** Drops the deferred messages (the connection they came from is gone). */
  forgetDeferred(): void {
    this.deferred.clear();
  }

  private bucket(type: BudgetedType, now: number): TokenBucket {
    let bucket = this.buckets.get(type);
    if (!bucket) {
      const { perSecond, burst } = MESSAGE_BUDGETS[type];
      bucket = new TokenBucket(perSecond, burst, now);
      this.buckets.set(type, bucket);
    }
    return bucket;
  }
}
