import { matchMaker } from '@colyseus/core';
import { ROOM_NAME, type RoomListing } from '@decla-red/game-core';
import type express from 'express';
import type { RoomMetadata } from '../room/metadata.js';
import { gameMetrics } from './metrics.js';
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
        players: room.clients,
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
}

/**
 * Adds the HTTP side of the server to an Express app: `/health`, `/state`, `/rooms`,
 * `/rooms/stream` (server-sent events), `/metrics`, and the static game and docs.
 */
export function installRoutes(app: express.Application, options: RouteOptions): void {
  const metrics = gameMetrics();
  app.disable('x-powered-by');
  // The lobby may be served from another origin (e.g. a dev server); listings are public anyway.
  app.use(['/rooms', '/state', '/health'], (_req, res, next) => {
    res.setHeader('Access-Control-Allow-Origin', '*');
    next();
  });
  app.get('/health', async (_req, res) => {
    const rooms = await listRooms().catch(() => null);
    res
      .status(rooms ? 200 : 503)
      .json({ ok: rooms !== null, name: options.serverName, rooms: rooms?.length ?? 0 });
  });
  app.get('/state', async (_req, res) => {
    // decla.red's /state: name, player count, limit, round progress; here summed over the rooms.
    const rooms = await listRooms();
    const players = rooms.reduce((sum, room) => sum + room.players, 0);
    const playerLimit = rooms.reduce((sum, room) => sum + room.playerLimit, 0);
    const roundProgress = rooms.reduce((max, room) => Math.max(max, room.roundProgress), 0);
    res.json({ name: options.serverName, players, playerLimit, roundProgress, rooms });
  });
  app.get('/rooms', async (_req, res) => {
    res.json(await listRooms());
  });
  app.get('/rooms/stream', (req, res) => {
    res.writeHead(200, {
      'Content-Type': 'text/event-stream',
      'Cache-Control': 'no-cache',
      Connection: 'keep-alive',
      'Access-Control-Allow-Origin': '*',
    });
    let last = '';
    const push = async () => {
      const body = JSON.stringify(await listRooms().catch(() => []));
      if (body !== last) res.write(`event: rooms\ndata: ${body}\n\n`);
      else res.write(': keep-alive\n\n');
      last = body;
    };
    void push();
    const timer = setInterval(() => void push(), options.streamIntervalMs ?? 1000);
    req.on('close', () => clearInterval(timer));
  });
  app.get('/metrics', async (_req, res) => {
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
}
