import type { IncomingMessage } from 'node:http';
import type { Logger } from '../lifecycle/logger.js';
import type { AddressBudget } from '../limits/address-budget.js';
import { budgetKey, clientAddress, type TrustProxy, trustFunction } from '../net/client-address.js';

type VerifyCallback = (accept: boolean, code?: number, message?: string) => void;

/**
 * Caps what one client address holds — open WebSockets plus its reserved seats — as the
 * `verifyClient` hook of the `ws` server (passed through `new WebSocketTransport({ verifyClient })`).
 * A socket that brings its own reservation (`?sessionId=`) turns it into the socket, so it does
 * not count twice. A refused upgrade gets HTTP 429.
 */
export class SocketLimiter {
  private readonly trusted: (address: string, i: number) => boolean;

  constructor(
    private readonly budget: AddressBudget,
    trust: TrustProxy,
    private readonly logger: Logger,
  ) {
    this.trusted = trustFunction(trust);
  }

  /** Open sockets of one address (for tests and metrics). */
  count(address: string): number {
    return this.budget.sockets(budgetKey(address));
  }

  readonly verifyClient = (info: { req: IncomingMessage }, accept: VerifyCallback): void => {
    const address = clientAddress(info.req, this.trusted);
    const key = budgetKey(address);
    const sessionId = new URL(info.req.url ?? '/', 'http://socket').searchParams.get('sessionId');
    const release = this.budget.openSocket(key, sessionId);
    if (!release) {
      this.logger.warn(
        { ip: address, seats: this.budget.seats(key) },
        'socket refused: too many connections from one address',
      );
      accept(false, 429, 'Too many connections from your address');
      return;
    }
    info.req.socket.once('close', release);
    accept(true);
  };
}
