/**
 * Writes that Colyseus awaits inside the room lifecycle — listing remove/persist/update when a
 * room disposes, locks or loses a client, the process-stats hset/hdel of shutdown, the lock
 * counters of joinOrCreate — must not stop that lifecycle halfway while Redis is away: a rejected
 * `driver.remove` left a room that never ran `onDispose` (its slot and timers leaked), a rejected
 * listing update left a consented leave unresolved, a rejected `hdel` ended SIGTERM before anyone
 * was told. While Redis is down these writes resolve at once without waiting for Redis (logged once
 * per kind and outage); a write that fails otherwise resolves too, logged (server.ts puts the
 * in-memory driver behind the same guard). Reads still reject, so matchmaking answers its 503.
 * What the skipped writes missed is repaired by the re-registration after recovery
 * (lifecycle/rooms-registry.ts writes this process's listings back through the unguarded driver,
 * so a failure there is seen and retried).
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

/** Decides per call; remembers which kinds it logged lately. */
export class OutageWrites {
  /** When each kind was last logged (cleared on recovery; otherwise logged again after a minute). */
  private readonly logged = new Map<string, number>();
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
    const last = this.logged.get(kind);
    if (last !== undefined && Date.now() - last < 60_000) return;
    this.logged.set(kind, Date.now());
    const down = this.isDown();
    this.logger.warn(
      { kind, err: error instanceof Error ? error.message : undefined },
      down
        ? 'Redis away: write skipped, re-registration repairs it on recovery'
        : 'matchmaking store write failed; the room goes on',
    );
  }

  /**
   * Calls one write. Always called: the driver's update applies $set/$inc to the room's listing
   * object before it writes, and that object is what the re-registration writes back.
   */
  call(kind: string, method: (...args: unknown[]) => unknown, target: unknown, args: unknown[]): unknown {
    const result: unknown = method.apply(target, args);
    if (!(result instanceof Promise)) return result;
    if (this.isDown()) {
      // Not waited for: ioredis would hold it until its retry gives up (up to a second).
      result.catch(() => {});
      this.note(kind);
      return Promise.resolve(undefined);
    }
    // A failed lifecycle write must not stop the lifecycle halfway (a dispose that never runs
    // onDispose, a leave that never closes its socket): logged, then resolved.
    return result.catch((error: unknown) => {
      this.note(kind, error);
      return undefined;
    });
  }

  /** Replaces `methods` of `target` (own properties shadow the prototype's) with resilient ones. */
  wrap(target: object, prefix: string, methods: readonly string[]): void {
    const callable = target as Record<string, unknown>;
    for (const name of methods) {
      const method = callable[name];
      if (typeof method !== 'function') continue;
      const kind = `${prefix}.${name}`;
      callable[name] = (...args: unknown[]) =>
        this.call(kind, method as (...a: unknown[]) => unknown, target, args);
    }
  }

  /**
   * A view of `driver` whose write methods go through {@link call}, looked up on every access, so
   * whatever the methods are replaced with later (a test's spy) is still covered.
   */
  proxy<T extends object>(driver: T, prefix = 'driver', methods: readonly string[] = DRIVER_WRITES): T {
    const writes = new Set(methods);
    return new Proxy(driver, {
      get: (target, property, receiver) => {
        const value: unknown = Reflect.get(target, property, receiver);
        if (typeof property !== 'string' || !writes.has(property) || typeof value !== 'function')
          return value;
        return (...args: unknown[]) =>
          this.call(`${prefix}.${property}`, value as (...a: unknown[]) => unknown, target, args);
      },
    });
  }
}
