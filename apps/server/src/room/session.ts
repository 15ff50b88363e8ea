import type { Client } from '@colyseus/core';
import type { ClientPayload } from '@decla-red/game-core';
import { ClientInterest } from './interest.js';
import { LatencyEstimate } from './latency-estimate.js';
import { ClientLimits } from './rate-limit.js';

/** First byte codes of full-state and patch frames (Colyseus Protocol.ROOM_STATE / ROOM_STATE_PATCH). */
const STATE_CODES = new Set([14, 15]);
const PROTOCOL_CODE_MASK = 31;

/** Byte counters of one connection, split like the `decla_sent_bytes_total` metric. */
export interface SentBytes {
  patch: number;
  message: number;
}

/** What the room keeps per human player, across reconnections. */
export class Session {
  readonly interest = new ClientInterest();
  /** Message budgets, deferred over-budget messages and strikes (see rate-limit.ts). */
  readonly limits = new ClientLimits<ClientPayload>();
  /**
   * Validated messages within budget, oldest first, waiting for the room's next tick, which
   * applies them all before the simulation steps (inbox.ts `drain`).
   */
  readonly queue: ClientPayload[] = [];
  readonly sent: SentBytes = { patch: 0, message: 0 };
  /** The server's own RTT measurement; bounds how far this player's shots rewind. */
  readonly latency = new LatencyEstimate();
  connected = true;
  /** Round trip the client last reported (clientStats), ms; 0 until then. */
  ping = 0;
  /** The `welcome` message is due (after joining and after every reconnection). */
  needsWelcome = true;
  /** When the last `rejected` notice went out (ms), to send at most one per second. */
  lastRejectedAt = Number.NEGATIVE_INFINITY;

  constructor(
    readonly id: string,
    public client: Client,
    private readonly onBytes: (kind: keyof SentBytes, bytes: number) => void,
  ) {
    this.bind(client);
  }

  /**
   * Attaches a (new) connection: its StateView and a byte counter around `client.raw`, which both
   * state patches and messages go through.
   */
  bind(client: Client): void {
    this.client = client;
    this.connected = true;
    this.needsWelcome = true;
    // Messages held back before a drop belong to the old connection.
    this.limits.forgetDeferred();
    this.queue.length = 0;
    client.view = this.interest.reset();
    this.latency.attach(client);
    const raw = client.raw.bind(client);
    client.raw = (data, options, cb) => {
      const kind: keyof SentBytes = STATE_CODES.has((data[0] ?? 0) & PROTOCOL_CODE_MASK)
        ? 'patch'
        : 'message';
      this.sent[kind] += data.byteLength;
      this.onBytes(kind, data.byteLength);
      raw(data, options, cb);
    };
  }
}
