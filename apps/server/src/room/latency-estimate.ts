import type { Client } from '@colyseus/core';
import type { RewindWindow } from '@decla-red/game-core';

/**
 * How far in the past the game client draws other players (its SnapshotBuffer's `delayMs`): a
 * shot's honest view age is about one round trip plus this, plus up to one 25 ms input step.
 */
export const VIEW_DELAY_MS = 100;
/** Half an input step: the frame waits 0–25 ms for its step on the client. */
const INPUT_WAIT_MS = 12.5;
/** Least jitter margin, ms (a LAN or same-host client still varies by a patch interval or so). */
export const MIN_MARGIN_MS = 50;
/** How often the server pings each socket, ms. */
export const PING_INTERVAL_MS = 500;

/** The raw `ws` socket of a Colyseus WebSocket client (what ping/pong frames go through). */
interface PingSocket {
  ping(data: Buffer): void;
  on(event: 'pong', listener: (data: Buffer) => void): unknown;
  once(event: 'close', listener: () => void): unknown;
  off(event: 'pong', listener: (data: Buffer) => void): unknown;
  readyState: number;
}

/**
 * The server's own round-trip measurement of one client: WebSocket ping frames (answered by the
 * browser's network stack, no game code involved) every {@link PING_INTERVAL_MS}, smoothed as TCP
 * does (RFC 6298: srtt ← 7/8·srtt + 1/8·r, rttvar ← 3/4·rttvar + 1/4·|srtt − r|). A client can
 * only make its estimate larger (by holding pongs back), never choose it per shot, and the rewind
 * stays within `MAX_REWIND_MS` regardless.
 */
export class LatencyEstimate {
  /** Smoothed round trip, ms (0 until the first pong). */
  srtt = 0;
  /** Smoothed mean deviation of the round trip, ms. */
  rttvar = 0;
  /** Pongs measured so far. */
  samples = 0;
  private sent = new Map<number, number>();
  private seq = 0;
  private detach: (() => void) | null = null;

  /** Adds one round-trip sample, ms. */
  add(rttMs: number): void {
    if (!Number.isFinite(rttMs) || rttMs < 0) return;
    if (this.samples === 0) {
      this.srtt = rttMs;
      this.rttvar = rttMs / 2;
    } else {
      this.rttvar = 0.75 * this.rttvar + 0.25 * Math.abs(this.srtt - rttMs);
      this.srtt = 0.875 * this.srtt + 0.125 * rttMs;
    }
    this.samples++;
  }

  /** The view age the server expects of this client's shots, ms. */
  get expectedViewAgeMs(): number {
    return this.srtt + VIEW_DELAY_MS + INPUT_WAIT_MS;
  }

  /** How far an honest claim may stray from {@link expectedViewAgeMs}, ms. */
  get marginMs(): number {
    return MIN_MARGIN_MS + 4 * this.rttvar;
  }

  /**
   * The window the simulation checks this client's claimed view ages against
   * (`Simulation.setRewindWindow`), or null before the first pong.
   */
  get window(): RewindWindow | null {
    return this.samples === 0 ? null : { expectedMs: this.expectedViewAgeMs, marginMs: this.marginMs };
  }

  /** Starts pinging a (new) connection; the previous one's listener is dropped. */
  attach(client: Client, now: () => number = () => performance.now()): void {
    this.detach?.();
    const socket = (client as unknown as { ref?: Partial<PingSocket> }).ref;
    if (!socket || typeof socket.ping !== 'function' || typeof socket.on !== 'function') return;
    const ws = socket as PingSocket;
    const onPong = (data: Buffer) => {
      // Only our pings carry a 4-byte sequence number; Colyseus' own heartbeat pongs are skipped.
      if (data.length !== 4) return;
      const at = this.sent.get(data.readUInt32BE(0));
      if (at === undefined) return;
      this.sent.delete(data.readUInt32BE(0));
      this.add(now() - at);
    };
    const ping = () => {
      if (ws.readyState !== 1) return;
      this.seq = (this.seq + 1) >>> 0;
      const seq = this.seq;
      // Unanswered pings are forgotten after a few intervals so the map stays small.
      if (this.sent.size > 8) this.sent.clear();
      this.sent.set(seq, now());
      const data = Buffer.alloc(4);
      data.writeUInt32BE(seq, 0);
      ws.ping(data);
    };
    ws.on('pong', onPong);
    ping();
    const timer = setInterval(ping, PING_INTERVAL_MS);
    timer.unref();
    this.detach = () => {
      clearInterval(timer);
      ws.off('pong', onPong);
      this.sent.clear();
      this.detach = null;
    };
    ws.once('close', () => this.detach?.());
  }
}
