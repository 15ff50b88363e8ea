/**
 * Puts the per-address budget in front of Colyseus' matchmaking route. Colyseus hands its route a
 * Fetch `Request` without the socket, so the address is taken here, on the Node request, before
 * Colyseus' own `request` listener runs, and carried to `invokeMethod` through AsyncLocalStorage
 * (nothing the client sends can set it).
 */
import { AsyncLocalStorage } from 'node:async_hooks';
import type { Server as HttpServer, IncomingMessage, ServerResponse } from 'node:http';
import { matchMaker, ServerError } from '@colyseus/core';
import type { Logger } from '../lifecycle/logger.js';
import { budgetKey, clientAddress, type TrustProxy, trustFunction } from '../net/client-address.js';
import type { AddressBudget, Refusal } from './address-budget.js';

/** HTTP status of a budget refusal. */
export const TOO_MANY = 429;

interface Call {
  key: string;
  sessionId?: string;
}

type Listener = (req: IncomingMessage, res: ServerResponse) => void;
type Invoke = typeof matchMaker.controller.invokeMethod;

/**
 * Answers a refusal: 429, `Retry-After`, and `{ error, reason }`, with the CORS headers Colyseus
 * gives its own answers (so a browser on another origin can read the reason).
 */
export function refuse(req: IncomingMessage, res: ServerResponse, refusal: Refusal): void {
  const body = JSON.stringify({ error: refusal.message, reason: refusal.reason });
  const controller = matchMaker.controller;
  const headers = new Headers();
  for (const [name, value] of Object.entries(req.headers)) {
    if (typeof value === 'string') headers.set(name, value);
  }
  res.writeHead(TOO_MANY, {
    ...controller.DEFAULT_CORS_HEADERS,
    ...controller.getCorsHeaders(headers),
    'content-type': 'application/json',
    'content-length': Buffer.byteLength(body),
    'retry-after': String(refusal.retryAfterSeconds),
  });
  res.end(body);
}

/**
 * Gates `POST /matchmake/*` of `http` by `budget` (rate, then seats) and wraps
 * `matchMaker.controller.invokeMethod` to record the reservation each call made and the private
 * rooms an address opens. Install after `server.listen()` (Colyseus binds its route there) and
 * after the matchmaking guard. Returns the function that removes both.
 */
export function installMatchmakeGate(
  http: HttpServer,
  budget: AddressBudget,
  trust: TrustProxy,
  logger: Logger,
): () => void {
  const log = logger.child({ component: 'budget' });
  const calls = new AsyncLocalStorage<Call>();
  const trusted = trustFunction(trust);
  const logged = new Map<string, { at: number; suppressed: number }>();
  const listeners = http.listeners('request') as Listener[];
  http.removeAllListeners('request');
  const forward = (req: IncomingMessage, res: ServerResponse) => {
    for (const listener of listeners) listener.call(http, req, res);
  };
  const gate: Listener = (req, res) => {
    if (req.method !== 'POST' || !req.url?.startsWith('/matchmake/')) return forward(req, res);
    const address = clientAddress(req, trusted);
    const key = budgetKey(address);
    const started = budget.beginMatchmake(key);
    if (typeof started !== 'function') {
      // One line per address and reason every 10 s: a flood must not become a flood of log lines.
      const quiet = `${key} ${started.reason}`;
      const last = logged.get(quiet);
      const now = Date.now();
      if (!last || now - last.at >= 10_000) {
        log.warn(
          { ip: address, reason: started.reason, suppressed: last?.suppressed ?? 0 },
          'matchmaking refused: address budget',
        );
        logged.set(quiet, { at: now, suppressed: 0 });
        if (logged.size > 10_000) logged.clear();
      } else last.suppressed++;
      // Drain the body so the connection stays usable for keep-alive clients.
      req.resume();
      return refuse(req, res, started);
    }
    const call: Call = { key };
    res.once('close', () => started(call.sessionId));
    calls.run(call, () => forward(req, res));
  };
  http.on('request', gate);

  const controller = matchMaker.controller;
  const inner: Invoke = controller.invokeMethod;
  const wrapped: Invoke = async function (this: typeof controller, method, roomName, options = {}, auth) {
    const call = calls.getStore();
    const source = (typeof options === 'object' && options !== null ? options : {}) as Record<
      string,
      unknown
    >;
    const opensPrivate = method === 'joinOrCreate' && source.private === true;
    if (call && opensPrivate) {
      const refusal = budget.mayOpenPrivate(call.key, (id) => matchMaker.getLocalRoomById(id) !== undefined);
      if (refusal) {
        log.warn({ key: call.key, reason: refusal.reason }, 'private room refused: address budget');
        throw new ServerError(TOO_MANY, refusal.message);
      }
    }
    const result = (await inner.call(this, method, roomName, options, auth)) as {
      sessionId?: string;
      roomId?: string;
    };
    if (call && typeof result?.sessionId === 'string') call.sessionId = result.sessionId;
    if (call && opensPrivate && result?.roomId) budget.openedPrivate(call.key, result.roomId);
    return result;
  };
  controller.invokeMethod = wrapped;
  return () => {
    if (controller.invokeMethod === wrapped) controller.invokeMethod = inner;
    if (http.listeners('request').includes(gate)) {
      http.removeListener('request', gate);
      for (const listener of listeners) http.on('request', listener);
    }
  };
}
