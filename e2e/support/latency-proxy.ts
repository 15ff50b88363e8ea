import { connect, createServer, type Socket } from 'node:net';
import type { RunningServer } from './servers.js';

/**
 * A TCP proxy in front of `target` that holds every chunk `oneWayMs` in each direction, in order
 * (like a long link; HTTP and the game's WebSocket alike): `oneWayMs = 75` is a 150 ms round trip.
 */
export async function startLatencyProxy(target: RunningServer, oneWayMs: number): Promise<RunningServer> {
  const { hostname, port } = new URL(target.baseUrl);
  const sockets = new Set<Socket>();
  /**
   * Copies `from` to `to`, each chunk `oneWayMs` after it arrived, strictly in order: one queue
   * and one timer per direction (separate timers per chunk may fire out of order when their due
   * times meet, which corrupted chunked HTTP bodies: net::ERR_INVALID_CHUNKED_ENCODING).
   */
  const delayed = (from: Socket, to: Socket) => {
    const queue: { at: number; chunk: Buffer | null }[] = [];
    let timer: NodeJS.Timeout | null = null;
    const flush = () => {
      timer = null;
      while (queue.length > 0 && (queue[0]?.at ?? 0) <= Date.now()) {
        const { chunk } = queue.shift() as { at: number; chunk: Buffer | null };
        if (to.destroyed) continue;
        if (chunk === null) to.end();
        else to.write(chunk);
      }
      const next = queue[0];
      if (next) timer = setTimeout(flush, Math.max(0, next.at - Date.now()));
    };
    const push = (chunk: Buffer | null) => {
      queue.push({ at: Date.now() + oneWayMs, chunk });
      if (timer === null) timer = setTimeout(flush, oneWayMs);
    };
    from.on('data', (chunk: Buffer) => push(chunk));
    from.on('end', () => push(null));
    from.on('error', () => to.destroy());
  };
  const server = createServer((client) => {
    const upstream = connect(Number(port), hostname);
    sockets.add(client).add(upstream);
    client.on('close', () => sockets.delete(client));
    upstream.on('close', () => sockets.delete(upstream));
    delayed(client, upstream);
    delayed(upstream, client);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const address = server.address();
  if (address === null || typeof address === 'string') throw new Error('e2e: latency proxy has no port');
  const baseUrl = `http://127.0.0.1:${address.port}/`;
  return {
    baseUrl,
    url: (path = '') => new URL(path.replace(/^\//, ''), baseUrl).href,
    stop: async () => {
      for (const s of sockets) s.destroy();
      await new Promise<void>((resolve) => server.close(() => resolve()));
    },
  };
}
