/**
 * Token bucket per client and message type: a burst of `burst` messages, refilled at `perSecond`.
 * Messages over the budget are dropped (not fatal); Colyseus' own `maxMessagesPerSecond` is the hard
 * stop that disconnects a client flooding far beyond any honest rate.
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
    this.last = now;
    this.tokens = Math.min(this.burst, this.tokens + (elapsed / 1000) * this.perSecond);
    if (this.tokens < 1) return false;
    this.tokens -= 1;
    return true;
  }
}

/** Budgets per message type: sustained rate and burst. */
export const MESSAGE_BUDGETS = {
  input: { perSecond: 90, burst: 30 },
  view: { perSecond: 4, burst: 8 },
  // Reported every 15 s; allow a little slack for a reconnecting client.
  clientStats: { perSecond: 1 / 10, burst: 3 },
  other: { perSecond: 2, burst: 5 },
} as const;

/** Message type → bucket for one client. */
export class ClientBudget {
  private readonly buckets = new Map<keyof typeof MESSAGE_BUDGETS, TokenBucket>();
  /** Messages dropped for any reason; a client over {@link ClientBudget.maxStrikes} is dropped. */
  strikes = 0;
  static readonly maxStrikes = 200;

  /** True when a message of `type` fits the budget at `now` (ms). */
  allow(type: string, now: number): boolean {
    const key = (type in MESSAGE_BUDGETS ? type : 'other') as keyof typeof MESSAGE_BUDGETS;
    let bucket = this.buckets.get(key);
    if (!bucket) {
      const { perSecond, burst } = MESSAGE_BUDGETS[key];
      bucket = new TokenBucket(perSecond, burst, now);
      this.buckets.set(key, bucket);
    }
    return bucket.take(now);
  }
}
