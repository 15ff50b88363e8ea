// jshttp's proxy-addr ships no types; only what net/client-address.ts calls is declared.
declare module 'proxy-addr' {
  import type { IncomingMessage } from 'node:http';

  /** Decides whether the hop `address` (index `i`, 0 = the socket peer) is a trusted proxy. */
  type Trust = (address: string, i: number) => boolean;

  /** The client address: the right-most hop of X-Forwarded-For that `trust` does not accept. */
  function proxyaddr(req: IncomingMessage, trust: Trust | string | string[]): string;

  namespace proxyaddr {
    /** Compiles a list of addresses, CIDR ranges or names (`loopback`, …) to a trust function. */
    function compile(value: string | string[]): Trust;
  }

  export = proxyaddr;
}
