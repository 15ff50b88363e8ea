import { afterEach, describe, expect, it } from 'vitest';
import type { TrustProxy } from '../src/net/client-address.js';
import { closeAgents, postFrom, type Upgrade, upgradeFrom } from './from-address.js';
import { startTestGame, type TestGame } from './helpers.js';
import { type ReverseProxy, startReverseProxy } from './reverse-proxy.js';

let t: TestGame | undefined;
let proxy: ReverseProxy | undefined;
const open: Upgrade[] = [];
afterEach(async () => {
  for (const socket of open.splice(0)) socket.close();
  await proxy?.close();
  await t?.game.close();
  t = proxy = undefined;
  closeAgents();
});

/**
 * Joins through the proxy from `from` as the game client does (reserve, then open the socket),
 * sending `forge` as X-Forwarded-For when given; true when the socket opened.
 */
async function joinThrough(url: string, from: string, forge?: string): Promise<boolean> {
  const headers: Record<string, string> = forge ? { 'x-forwarded-for': forge } : {};
  const seat = await postFrom(url, '/matchmake/joinOrCreate/decla.red', { playerName: 'p' }, from, headers);
  if (seat.status !== 200) return false;
  const { processId, roomId, sessionId } = JSON.parse(seat.body) as Record<string, string>;
  const socket = await upgradeFrom(url, `/${processId}/${roomId}?sessionId=${sessionId}`, from, headers);
  open.push(socket);
  return socket.accepted;
}

interface Opened {
  honest: number;
  forger: number;
  other: number;
}

async function socketsPerClient(trustProxy: TrustProxy): Promise<Opened> {
  t = await startTestGame(
    { botCount: 0 },
    {},
    { trustProxy, maxSocketsPerIp: 8, matchmakeRate: 2, matchmakeBurst: 12 },
  );
  proxy = await startReverseProxy(t.url);
  const opened: Opened = { honest: 0, forger: 0, other: 0 };
  for (let i = 0; i < 12; i++) {
    if (await joinThrough(proxy.url, '127.0.0.2')) opened.honest++;
    // A different forged first hop on every request, as a client dodging the cap would write.
    if (await joinThrough(proxy.url, '127.0.0.3', `10.9.8.${i}`)) opened.forger++;
  }
  for (let i = 0; i < 12; i++) {
    if (await joinThrough(proxy.url, '127.0.0.4')) opened.other++;
  }
  return opened;
}

describe('behind a reverse proxy that appends X-Forwarded-For (as nginx does)', () => {
  for (const trust of [1, ['127.0.0.1']] as const) {
    it(`--trust-proxy ${String(trust)}: 8 sockets per real client, 8 for a forger, clients apart`, async () => {
      const opened = await socketsPerClient(trust);
      console.log(`trust-proxy ${String(trust)}: sockets opened of 12 tries`, opened);
      expect(opened).toEqual({ honest: 8, forger: 8, other: 8 });
      const budget = t!.game.budget;
      expect(['127.0.0.2', '127.0.0.3', '127.0.0.4'].map((ip) => budget.sockets(ip))).toEqual([8, 8, 8]);
      // Nothing counted under the proxy's own address or a forged one.
      expect(budget.sockets('127.0.0.1') + budget.sockets('10.9.8.0')).toBe(0);
    }, 30_000);
  }

  it('without --trust-proxy every player behind the proxy is the proxy', async () => {
    const opened = await socketsPerClient(0);
    expect(opened.honest + opened.forger + opened.other).toBe(8);
  }, 30_000);
});
