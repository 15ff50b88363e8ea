/**
 * Where a request comes from, as well-kept servers derive it: the socket's peer, or — behind
 * proxies the operator names — the right-most hop of X-Forwarded-For that is not one of those
 * proxies. The left part of the header is whatever the client wrote, so it never decides anything.
 * Parsing and CIDR matching are jshttp's `proxy-addr` (the one Express uses).
 */
import type { IncomingMessage } from 'node:http';
import { isIPv6 } from 'node:net';
import proxyaddr from 'proxy-addr';

/**
 * Which proxies in front of the server are trusted: a hop count (0 = none, the socket peer is the
 * client; 1 = one proxy such as nginx on the same machine) or a list of addresses / CIDR ranges.
 */
export type TrustProxy = number | readonly string[];

/**
 * Reads `--trust-proxy`: a whole number of hops (`1`), a comma-separated list of addresses or
 * CIDR ranges (`10.0.0.0/8,127.0.0.1`), or `false`/`off`. Returns a sentence saying what is wrong
 * instead when the value is not one of those (`true` is refused: trusting every hop means trusting
 * the client's own header).
 */
export function parseTrustProxy(value: string): TrustProxy | string {
  const text = value.trim();
  if (/^(false|no|off)$/i.test(text)) return 0;
  if (/^\d+$/.test(text)) {
    const hops = Number(text);
    return hops <= 16 ? hops : 'must be at most 16 hops';
  }
  if (/^(true|yes|on)$/i.test(text) || text === '') {
    return 'takes the proxies to trust, a hop count (1) or addresses/CIDR ranges (10.0.0.0/8,127.0.0.1); "true" would trust the header the client writes';
  }
  const list = text.split(',').map((part) => part.trim());
  try {
    proxyaddr.compile(list);
  } catch (error) {
    return `is not a hop count or a list of addresses/CIDR ranges (${(error as Error).message})`;
  }
  return list;
}

/** Compiles a {@link TrustProxy} once into the function proxy-addr asks per hop. */
export function trustFunction(trust: TrustProxy): (address: string, i: number) => boolean {
  if (typeof trust === 'number') return (_address, i) => i < trust;
  const compiled = proxyaddr.compile([...trust]);
  return (address) => compiled(address, 0);
}

/** The client address of a request (`::ffff:` prefixes of IPv4 peers removed). */
export function clientAddress(
  req: IncomingMessage,
  trust: TrustProxy | ((address: string, i: number) => boolean),
): string {
  const fn = typeof trust === 'function' ? trust : trustFunction(trust);
  let address: string;
  try {
    address = proxyaddr(req, fn);
  } catch {
    address = req.socket?.remoteAddress ?? 'unknown';
  }
  return address.startsWith('::ffff:') ? address.slice(7) : address;
}

/**
 * The key budgets count an address under: IPv4 as is, IPv6 by its /64 (one subscriber's
 * allocation: a host can pick any of 2^64 addresses in it, so counting single addresses would
 * give it an unlimited budget).
 */
export function budgetKey(address: string): string {
  if (!isIPv6(address)) return address;
  const [head = '', tail] = address.split('::');
  const left = head ? head.split(':') : [];
  const right = tail === undefined ? [] : tail ? tail.split(':') : [];
  const missing = 8 - left.length - right.length;
  const groups = [...left, ...Array.from({ length: Math.max(0, missing) }, () => '0'), ...right];
  const prefix = groups.slice(0, 4).map((group) => Number.parseInt(group || '0', 16).toString(16));
  return `${prefix.join(':')}::/64`;
}
