import { createHash, timingSafeEqual } from 'node:crypto';
import { matchMaker } from '@colyseus/core';
import { ROOM_NAME, type RoomListing } from '@decla-red/game-core';
import type express from 'express';
import { asError, serverLogger } from '../lifecycle/logger.js';
import type { AddressBudget } from '../limits/address-budget.js';
import { gameMetrics } from '../metrics/metrics.js';
import { budgetKey, clientAddress, type TrustProxy, trustFunction } from '../net/client-address.js';
import type { RoomMetadata } from '../room/metadata.js';
import { RoomsFeed } from './rooms-feed.js';
import { serveStatic, staticRoots } from './static.js';

export type { RoomListing };

/** Reads every listed game room from the matchmaker (all processes when Redis is used). */
export async function listRooms(): Promise<RoomListing[]> {
  const rooms = await matchMaker.query({ name: ROOM_NAME });
  return rooms
    .filter((room) => !room.private && !room.unlisted)
    .map((room) => {
      const meta = (room.metadata ?? {}) as Partial<RoomMetadata>;
      return {
        roomId: room.roomId,
        processId: room.processId,
        name: meta.name ?? ROOM_NAME,
        // Only connected players: those in their reconnect window are counted apart.
        players: Math.max(0, room.clients - (meta.reconnecting ?? 0)),
        reconnecting: meta.reconnecting ?? 0,
        playerLimit: room.maxClients,
        bots: meta.bots ?? 0,
        round: meta.round ?? 1,
        phase: meta.phase ?? 'playing',
        roundProgress: meta.roundProgress ?? 0,
        locked: room.locked === true,
      };
    })
    .sort((a, b) => a.name.localeCompare(b.name) || a.roomId.localeCompare(b.roomId));
}

/** Options of {@link installRoutes}. */
export interface RouteOptions {
  /** Built game client served at `/` (default: apps/game/dist of this workspace). */
  gameDir: string | null;
  /** Built docs served at `/docs/` (default: apps/docs/dist). */
  docsDir: string | null;
  /** Name reported by `/state` and `/health`. */
  serverName: string;
  /** Interval of the `/rooms/stream` poll, ms. @defaultValue 1000 */
  streamIntervalMs?: number;
  /** Open `/rooms/stream` connections at most. @defaultValue 64 */
  maxStreams?: number;
  /** When set, `/metrics` answers 401 without `Authorization: Bearer <token>`. @defaultValue null */
  metricsToken?: string | null;
  /** Per-address shares (of `/rooms/stream` here). @defaultValue none */
  budget?: AddressBudget;
  /** Proxies whose X-Forwarded-For hops are trusted (see net/client-address.ts). @defaultValue 0 */
  trustProxy?: TrustProxy;
  /** Why the server is degraded (Redis lost, shutting down), or null; `/health` answers 503 then. */
  problem?: () => string | null;
  /** The listing query. @defaultValue {@link listRooms} */
  queryRooms?: () => Promise<RoomListing[]>;
}

/** What {@link installRoutes} set up that the server must stop on shutdown. */
export interface InstalledRoutes {
  /** The shared `/rooms/stream` poller; `close()` ends every stream. */
  feed: RoomsFeed;
}

/** Rejects after `ms` so a hung Redis cannot hold a request forever. */
function withTimeout<T>(promise: Promise<T>, ms: number): Promise<T> {
  return new Promise<T>((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`no answer within ${ms} ms`)), ms);
    promise.then(resolve, reject).finally(() => clearTimeout(timer));
  });
}

/** Constant-time comparison of a bearer header with the expected token. */
function bearerMatches(header: string | undefined, token: string): boolean {
  const given = /^Bearer (.+)$/.exec(header ?? '')?.[1] ?? '';
  const digest = (value: string) => createHash('sha256').update(value).digest();
  return timingSafeEqual(digest(given), digest(token));
}

/**
 * Adds the HTTP side of the server to an Express app: `/health`, `/state`, `/rooms`,
 * `/rooms/stream` (server-sent events), `/metrics`, and the static game and docs. Errors answer
 * JSON (`{ error }`) without stack traces.
 */
export function installRoutes(app: express.Application, options: RouteOptions): InstalledRoutes {
  const metrics = gameMetrics();
  const log = serverLogger().child({ component: 'http' });
  const query = options.queryRooms ?? listRooms;
  const problem = options.problem ?? (() => null);
  const rooms = () => withTimeout(query(), 3000);
  const feed = new RoomsFeed(query, {
    intervalMs: options.streamIntervalMs ?? 1000,
    maxStreams: options.maxStreams ?? 64,
    logger: log,
  });
  app.disable('x-powered-by');
  // The lobby may be served from another origin (e.g. a dev server); listings are public anyway.
  app.use(['/rooms', '/state', '/health'], (_req, res, next) => {
    res.setHeader('Access-Control-Allow-Origin', '*');
    next();
  });
  app.get('/health', async (_req, res) => {
    const known = problem();
    const listed = known ? null : await rooms().catch((error: unknown) => asError(error));
    const reason = known ?? (listed instanceof Error ? `room listing failed: ${listed.message}` : null);
    const body = {
      ok: reason === null,
      name: options.serverName,
      rooms: Array.isArray(listed) ? listed.length : 0,
    };
    res.status(reason ? 503 : 200).json(reason ? { ...body, reason } : body);
  });
  app.get('/state', async (_req, res) => {
    // decla.red's /state: name, player count, limit, round progress; here summed over the rooms.
    const listed = await rooms();
    const players = listed.reduce((sum, room) => sum + room.players, 0);
    const playerLimit = listed.reduce((sum, room) => sum + room.playerLimit, 0);
    const roundProgress = listed.reduce((max, room) => Math.max(max, room.roundProgress), 0);
    res.json({ name: options.serverName, players, playerLimit, roundProgress, rooms: listed });
  });
  app.get('/rooms', async (_req, res) => {
    res.json(await rooms());
  });
  const trusted = trustFunction(options.trustProxy ?? 0);
  app.get('/rooms/stream', (req, res) => {
    const address = clientAddress(req, trusted);
    const release = options.budget ? options.budget.openStream(budgetKey(address)) : () => {};
    if (!release) {
      log.warn({ ip: address }, 'rooms stream refused: address holds its share');
      res.status(429).setHeader('Retry-After', '30').json({
        error: 'your address has too many open room streams; poll /rooms instead',
        reason: 'streams',
      });
      return;
    }
    res.once('close', release);
    if (!feed.add(res)) {
      log.warn({ open: feed.size }, 'rooms stream refused: too many open streams');
      res.status(503).json({ error: 'too many open room streams; poll /rooms instead' });
    }
  });
  app.get('/metrics', async (req, res) => {
    if (options.metricsToken && !bearerMatches(req.headers.authorization, options.metricsToken)) {
      res.status(401).setHeader('WWW-Authenticate', 'Bearer').json({ error: 'metrics need a bearer token' });
      return;
    }
    res.setHeader('Content-Type', metrics.registry.contentType);
    res.send(await metrics.registry.metrics());
  });
  const roots = { game: options.gameDir ?? staticRoots.game, docs: options.docsDir ?? staticRoots.docs };
  // Last: everything else is the game (single-page fallback) or the docs. Colyseus' own routes
  // (matchmaking) are matched before Express sees the request.
  app.use((req, res, next) => {
    if (req.method !== 'GET' && req.method !== 'HEAD') return next();
    serveStatic(req, res, roots);
  });
  app.use((_req: express.Request, res: express.Response) => {
    res.status(404).json({ error: 'not found' });
  });
  // Express 5 routes rejected promises here; answer JSON, keep the stack in the log.
  app.use((error: unknown, req: express.Request, res: express.Response, _next: express.NextFunction) => {
    const status = req.path.startsWith('/rooms') || req.path === '/state' ? 503 : 500;
    log.error({ err: asError(error), path: req.path }, 'request failed');
    if (res.headersSent) {
      res.end();
      return;
    }
    res.status(status).json({ error: status === 503 ? 'room listing unavailable' : 'internal error' });
  });
  return { feed };
}
