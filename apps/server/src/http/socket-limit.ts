import type { IncomingMessage } from 'node:http';
import type { Logger } from '../lifecycle/logger.js';

/** The client address of a request: the socket's, or X-Forwarded-For's first hop when trusted. */
export function clientAddress(req: IncomingMessage, trustProxy: boolean): string {
  if (trustProxy) {
    const header = req.headers['x-forwarded-for'];
    const first = (Array.isArray(header) ? header[0] : header)?.split(',')[0]?.trim();
    if (first) return first;
  }
  const address = req.socket.remoteAddress ?? 'unknown';
  return address.startsWith('::ffff:') ? address.slice(7) : address;
}

type VerifyCallback = (accept: boolean, code?: number, message?: string) => void;

/**
 * Caps concurrent WebSockets per client address, as the `verifyClient` hook of the `ws` server
 * (passed through `new WebSocketTransport({ verifyClient })`). A refused upgrade gets HTTP 429.
 */
export class SocketLimiter {
  private readonly open = new Map<string, number>();

  constructor(
    readonly maxPerAddress: number,
    readonly trustProxy: boolean,
    private readonly logger: Logger,
  ) {}

  /** Open sockets of one address (for tests and metrics). */
  count(address: string): number {
    return this.open.get(address) ?? 0;
  }

  readonly verifyClient = (info: { req: IncomingMessage }, accept: VerifyCallback): void => {
    const address = clientAddress(info.req, this.trustProxy);
    const current = this.count(address);
    if (current >= this.maxPerAddress) {
      this.logger.warn(
        { ip: address, open: current },
        'socket refused: too many connections from one address',
      );
      accept(false, 429, 'Too many connections from your address');
      return;
    }
    this.open.set(address, current + 1);
    info.req.socket.once('close', () => {
      const left = this.count(address) - 1;
      if (left > 0) this.open.set(address, left);
      else this.open.delete(address);
    });
    accept(true);
  };
}
