import { EventEmitter } from 'node:events';
import { RedisDriver } from '@colyseus/redis-driver';
import { RedisPresence } from '@colyseus/redis-presence';
import { Redis, type RedisOptions } from 'ioredis';
import type { Logger } from './logger.js';
import { DRIVER_WRITES, OutageWrites, PRESENCE_WRITES } from './redis-writes.js';

/**
 * ioredis settings for a server that must outlive Redis: commands fail after one reconnection
 * attempt instead of twenty (a join during an outage gets its answer in about a second), and
 * reconnection goes on forever at most a second apart, so recovery is noticed at once.
 */
const CLIENT_OPTIONS: RedisOptions = {
  maxRetriesPerRequest: 1,
  connectTimeout: 2000,
  retryStrategy: (times) => Math.min(100 * times, 1000),
};

/**
 * Makes a RedisDriver recover from a failed listing: the stock one caches the in-flight `hgetall`
 * and clears that cache only on success, so after one failure during an outage every later query
 * got the same rejected promise, forever (the lobby stayed empty and `/health` at 503 after Redis
 * was back). Returns the same driver.
 */
export function recoverListings(driver: RedisDriver): RedisDriver {
  const internals = driver as unknown as {
    getRooms(roomName?: string): Promise<unknown>;
    _concurrentRoomCacheRequest?: unknown;
    _roomCacheRequestByName: Record<string, unknown>;
  };
  const getRooms = internals.getRooms.bind(driver);
  internals.getRooms = (roomName?: string) => {
    const request = getRooms(roomName);
    request.catch(() => {
      internals._concurrentRoomCacheRequest = undefined;
      delete internals._roomCacheRequestByName[roomName as string];
    });
    return request;
  };
  return driver;
}

/**
 * Colyseus calls several presence and driver methods without awaiting them (lobby broadcasts,
 * stats writes, listing removals). During an outage each of those would be an unhandled rejection.
 * This attaches a handler to every returned promise, so a caller that awaits still sees the error
 * and one that does not leaves nothing unhandled; the outage itself is logged once by the backend.
 */
function settleQuietly(target: object, methods: readonly string[]): void {
  const callable = target as Record<string, unknown>;
  for (const name of methods) {
    const method = callable[name];
    if (typeof method !== 'function') continue;
    callable[name] = (...args: unknown[]) => {
      const result: unknown = method.apply(target, args);
      if (result instanceof Promise) result.catch(() => {});
      return result;
    };
  }
}

const PRESENCE_METHODS = [
  'publish',
  'subscribe',
  'unsubscribe',
  'channels',
  'exists',
  'get',
  'del',
  'hset',
  'hget',
  'hdel',
  'hgetall',
  'hincrby',
  'hincrbyex',
  'sadd',
  'srem',
  'setex',
  'expire',
] as const;
const DRIVER_METHODS = [
  'persist',
  'update',
  'remove',
  'cleanup',
  'findOne',
  'findByIds',
  'query',
  'has',
] as const;

/** RedisPresence whose connections report to us instead of logging every failed retry. */
class WatchedRedisPresence extends RedisPresence {
  constructor(client: Redis, watch: (name: string, connection: Redis) => void) {
    super(client);
    const { pub, sub } = this as unknown as { pub: Redis; sub: Redis };
    pub.removeAllListeners('error');
    sub.removeAllListeners('error');
    watch('presence', pub);
    watch('subscriber', sub);
  }
}

/**
 * Redis presence + driver for Colyseus with the connection state made visible: {@link problem}
 * says whether matchmaking works right now, one line is logged when Redis is lost and one when it
 * is back, and `recovered` is emitted on every return so the server can re-register its rooms
 * (a Redis restarted without persistence has forgotten them).
 */
export class RedisBackend extends EventEmitter<{ recovered: []; lost: [] }> {
  readonly presence: RedisPresence;
  /** The driver Colyseus uses: {@link rawDriver} with its writes guarded (redis-writes.ts). */
  readonly driver: RedisDriver;
  /** The driver itself, whose writes reject when they fail (the re-registration uses it). */
  readonly rawDriver: RedisDriver;
  private readonly connections = new Map<string, Redis>();
  private readonly up = new Set<string>();
  private lostAt: number | null = null;
  private closing = false;
  /** The awaited writes that resolve while Redis is away (see lifecycle/redis-writes.ts). */
  readonly writes: OutageWrites;

  constructor(
    readonly url: string,
    private readonly logger: Logger,
  ) {
    super();
    const driverClient = new Redis(url, CLIENT_OPTIONS);
    this.watch('driver', driverClient);
    this.rawDriver = recoverListings(new RedisDriver(driverClient));
    this.presence = new WatchedRedisPresence(new Redis(url, CLIENT_OPTIONS), (name, connection) =>
      this.watch(name, connection),
    );
    // Down = lost after having been up: writes issued while first connecting wait in ioredis' queue.
    this.writes = new OutageWrites(() => this.lostAt !== null, logger);
    this.driver = this.writes.proxy(this.rawDriver, 'driver', DRIVER_WRITES);
    this.writes.wrap(this.presence, 'presence', PRESENCE_WRITES);
    this.on('recovered', () => this.writes.recovered());
    settleQuietly(this.driver, DRIVER_METHODS);
    settleQuietly(this.presence, PRESENCE_METHODS);
  }

  /** Why matchmaking cannot work now, or null when every connection is ready. */
  get problem(): string | null {
    if (this.up.size === this.connections.size) return null;
    const down = [...this.connections.keys()].filter((name) => !this.up.has(name));
    return `Redis is unreachable (${down.join(', ')} connection${down.length > 1 ? 's' : ''} down)`;
  }

  /** Resolves once every connection is ready; rejects after `timeoutMs`. */
  async ready(timeoutMs = 10_000): Promise<void> {
    const deadline = Date.now() + timeoutMs;
    while (this.problem !== null) {
      if (Date.now() > deadline) throw new Error(`${this.problem} at ${this.url}`);
      await new Promise((resolve) => setTimeout(resolve, 50));
    }
  }

  /** Stops reconnecting (the presence and driver `shutdown()` quit their connections). */
  close(): void {
    this.closing = true;
  }

  private watch(name: string, connection: Redis): void {
    this.connections.set(name, connection);
    if (connection.status === 'ready') this.up.add(name);
    connection.on('ready', () => {
      this.up.add(name);
      if (this.problem === null && this.lostAt !== null) {
        this.logger.info({ downSeconds: (Date.now() - this.lostAt) / 1000 }, 'Redis is back');
        this.lostAt = null;
        this.emit('recovered');
      }
    });
    const down = (error?: Error) => {
      const wasUp = this.problem === null;
      this.up.delete(name);
      if (!wasUp || this.closing) return;
      this.lostAt = Date.now();
      this.logger.error({ err: error, url: this.url }, 'Redis connection lost; rooms keep running');
      this.emit('lost');
    };
    // ioredis emits `error` for every failed attempt; only the first of an outage is logged.
    connection.on('error', (error: Error) => down(error));
    connection.on('close', () => down());
  }
}
