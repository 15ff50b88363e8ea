/**
 * Writes that Colyseus awaits inside the room lifecycle — listing remove/persist/update when a
 * room disposes, locks or loses a client, the process-stats hset/hdel of shutdown, the lock
 * counters of joinOrCreate — must not stop that lifecycle halfway while Redis is away: a rejected
 * `driver.remove` left a room that never ran `onDispose` (its slot and timers leaked), a rejected
 * listing update left a consented leave unresolved, a rejected `hdel` ended SIGTERM before anyone
 * was told. While Redis is down these writes resolve at once without waiting for Redis (logged once
 * per kind and outage); a write that fails with a connection error resolves too. Reads still reject, so
 * matchmaking answers its 503. What the skipped writes missed is repaired by the re-registration
 * after recovery (lifecycle/rooms-registry.ts writes this process's listings back).
 */
import type { Logger } from './logger.js';

/** Listing writes of the Colyseus driver. */
export const DRIVER_WRITES = ['persist', 'update', 'remove', 'cleanup'] as const;
/** Presence writes Colyseus awaits (stats, locks, session index) or fires (lobby publish). */
export const PRESENCE_WRITES = [
  'hset',
  'hdel',
  'del',
  'setex',
  'expire',
  'sadd',
  'srem',
  'hincrby',
  'hincrbyex',
  'publish',
] as const;

/** ioredis' words for "the connection is not there", as opposed to a command Redis refused. */
const CONNECTION_ERROR =
  /Connection is closed|max retries|ECONNREFUSED|ECONNRESET|Stream isn't writeable|EPIPE/i;

/** Decides per call; remembers which kinds it already logged during this outage. */
export class OutageWrites {
  private readonly logged = new Set<string>();
  /** Writes skipped or swallowed since the process started, per kind (for tests and logs). */
  readonly skipped = new Map<string, number>();

  constructor(
    private readonly isDown: () => boolean,
    private readonly logger: Logger,
  ) {}

  /** Called when Redis is back: the next outage logs each kind again. */
  recovered(): void {
    this.logged.clear();
  }

  private note(kind: string, error?: unknown): void {
    this.skipped.set(kind, (this.skipped.get(kind) ?? 0) + 1);
    if (this.logged.has(kind)) return;
    this.logged.add(kind);
    this.logger.warn(
      { kind, err: error instanceof Error ? error.message : undefined },
      'Redis away: write skipped, re-registration repairs it on recovery',
    );
  }

  /** Replaces `methods` of `target` (own properties shadow the prototype's) with resilient ones. */
  wrap(target: object, prefix: string, methods: readonly string[]): void {
    const callable = target as Record<string, unknown>;
    for (const name of methods) {
      const method = callable[name];
      if (typeof method !== 'function') continue;
      const kind = `${prefix}.${name}`;
      callable[name] = (...args: unknown[]) => {
        // Always called: the driver's update applies $set/$inc to the room's listing object before
        // it writes, and that object is what the re-registration writes back.
        const result: unknown = method.apply(target, args);
        if (!(result instanceof Promise)) return result;
        if (this.isDown()) {
          // Not waited for: ioredis would hold it until its retry gives up (up to a second).
          result.catch(() => {});
          this.note(kind);
          return Promise.resolve(undefined);
        }
        return result.catch((error: unknown) => {
          const message = error instanceof Error ? error.message : String(error);
          if (!this.isDown() && !CONNECTION_ERROR.test(message)) throw error;
          this.note(kind, error);
          return undefined;
        });
      };
    }
  }
}
