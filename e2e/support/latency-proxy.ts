import { connect, createServer, type Socket } from 'node:net';
import type { RunningServer } from './servers.js';

/**
 * A TCP proxy in front of `target` that holds every chunk `oneWayMs` in each direction, in order
 * (like a long link; HTTP and the game's WebSocket alike): `oneWayMs = 75` is a 150 ms round trip.
 */
export async function startLatencyProxy(target: RunningServer, oneWayMs: number): Promise<RunningServer> {
  const { hostname, port } = new URL(target.baseUrl);
  const sockets = new Set<Socket>();
  /** Copies `from` to `to`, each chunk `oneWayMs` later than it arrived and never before the previous. */
  const delayed = (from: Socket, to: Socket) => {
    let last = 0;
    from.on('data', (chunk) => {
      const at = Math.max(last, Date.now() + oneWayMs);
      last = at;
      setTimeout(() => {
        if (!to.destroyed) to.write(chunk);
      }, at - Date.now());
    });
    from.on('end', () => setTimeout(() => to.end(), Math.max(0, last - Date.now()) + 1));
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
