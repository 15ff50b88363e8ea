/**
 * What one client address may hold of the things that cost the server: seats (open sockets plus
 * seat reservations, reserved but not yet connected, plus matchmaking calls still in flight),
 * matchmaking calls per second (a token bucket), private rooms and `/rooms/stream` connections.
 * Addresses are counted by `budgetKey` (IPv6 by /64). Pure bookkeeping: the HTTP gate, the
 * socket limiter and the routes ask it and tell it what happened.
 */

/** Limits of one address. */
export interface AddressLimits {
  /** Open sockets + reserved seats + matchmaking calls in flight. */
  maxSeats: number;
  /** Matchmaking calls per second, sustained. */
  matchmakeRate: number;
  /** Matchmaking calls in a burst (the bucket's size). */
  matchmakeBurst: number;
  /** Private rooms alive that this address opened. */
  maxPrivateRooms: number;
  /** Open `/rooms/stream` connections. */
  maxStreams: number;
  /** Seconds a reservation counts before it is taken as lapsed (the room's own timeout + slack). */
  reservationSeconds: number;
}

/** A refusal: why, and when trying again makes sense. */
export interface Refusal {
  reason: 'rate' | 'seats' | 'private-rooms' | 'streams';
  message: string;
  retryAfterSeconds: number;
}

interface Entry {
  sockets: number;
  inFlight: number;
  reservations: Set<string>;
  tokens: number;
  refilledAt: number;
  privateRooms: Set<string>;
  streams: number;
}

/** Per-address bookkeeping; one per server. */
export class AddressBudget {
  private readonly entries = new Map<string, Entry>();
  /** sessionId → [key, lapse timer] of every reservation not yet used. */
  private readonly reserved = new Map<string, [string, NodeJS.Timeout]>();

  constructor(
    readonly limits: Readonly<AddressLimits>,
    private readonly now: () => number = Date.now,
  ) {}

  private entry(key: string): Entry {
    let entry = this.entries.get(key);
    if (!entry) {
      entry = {
        sockets: 0,
        inFlight: 0,
        reservations: new Set(),
        tokens: this.limits.matchmakeBurst,
        refilledAt: this.now(),
        privateRooms: new Set(),
        streams: 0,
      };
      this.entries.set(key, entry);
    }
    return entry;
  }

  /** Forgets an address that holds nothing and whose bucket is full again. */
  private sweep(key: string): void {
    const e = this.entries.get(key);
    if (!e || e.sockets || e.inFlight || e.reservations.size || e.privateRooms.size || e.streams) return;
    this.refill(e);
    if (e.tokens >= this.limits.matchmakeBurst) this.entries.delete(key);
  }

  private refill(e: Entry): void {
    const now = this.now();
    const rate = this.limits.matchmakeRate;
    e.tokens = Math.min(this.limits.matchmakeBurst, e.tokens + ((now - e.refilledAt) / 1000) * rate);
    e.refilledAt = now;
  }

  /** Seats an address holds: open sockets, unused reservations, calls in flight. */
  seats(key: string): number {
    const e = this.entries.get(key);
    return e ? e.sockets + e.reservations.size + e.inFlight : 0;
  }

  /** Unused reservations of an address. */
  reservations(key: string): number {
    return this.entries.get(key)?.reservations.size ?? 0;
  }

  /**
   * A matchmaking call starts: takes a token and a seat, or says why not. On success the caller
   * must call the returned `done` exactly once, with the reservation's sessionId if one was made.
   */
  beginMatchmake(key: string): Refusal | ((sessionId?: string) => void) {
    const e = this.entry(key);
    this.refill(e);
    if (e.tokens < 1) {
      const wait = Math.ceil((1 - e.tokens) / this.limits.matchmakeRate);
      return {
        reason: 'rate',
        message: `too many matchmaking requests from your address; try again in ${wait} s`,
        retryAfterSeconds: wait,
      };
    }
    e.tokens -= 1;
    if (this.seats(key) >= this.limits.maxSeats) {
      const wait = Math.ceil(this.limits.reservationSeconds);
      return {
        reason: 'seats',
        message: `your address holds its limit of ${this.limits.maxSeats} seats (connections and reserved seats)`,
        retryAfterSeconds: wait,
      };
    }
    e.inFlight++;
    let finished = false;
    return (sessionId) => {
      if (finished) return;
      finished = true;
      e.inFlight--;
      if (sessionId) this.reserve(key, sessionId);
      else this.sweep(key);
    };
  }

  private reserve(key: string, sessionId: string): void {
    this.entry(key).reservations.add(sessionId);
    const lapse = setTimeout(() => this.release(sessionId), this.limits.reservationSeconds * 1000);
    lapse.unref();
    this.reserved.set(sessionId, [key, lapse]);
  }

  /** Drops a reservation (used by its socket, or lapsed). */
  private release(sessionId: string): void {
    const held = this.reserved.get(sessionId);
    if (!held) return;
    const [key, lapse] = held;
    clearTimeout(lapse);
    this.reserved.delete(sessionId);
    this.entries.get(key)?.reservations.delete(sessionId);
    this.sweep(key);
  }

  /**
   * A socket wants to open with the reservation `sessionId` (if any): its own reservation turns
   * into the socket, so it does not count twice. Returns the function to call when it closes, or
   * null when the address already holds its seats.
   */
  openSocket(key: string, sessionId: string | null): (() => void) | null {
    const e = this.entry(key);
    const own = sessionId !== null && e.reservations.has(sessionId) ? 1 : 0;
    if (this.seats(key) - own >= this.limits.maxSeats) {
      this.sweep(key);
      return null;
    }
    // Counted first: releasing the reservation must not find the entry empty and forget it.
    e.sockets++;
    if (own && sessionId) this.release(sessionId);
    let closed = false;
    return () => {
      if (closed) return;
      closed = true;
      e.sockets--;
      this.sweep(key);
    };
  }

  /** Open sockets of an address. */
  sockets(key: string): number {
    return this.entries.get(key)?.sockets ?? 0;
  }

  /**
   * May this address open another private room? `alive` tells whether a room it opened earlier
   * still exists (disposed rooms stop counting).
   */
  mayOpenPrivate(key: string, alive: (roomId: string) => boolean): Refusal | null {
    const e = this.entry(key);
    for (const roomId of e.privateRooms) if (!alive(roomId)) e.privateRooms.delete(roomId);
    if (e.privateRooms.size < this.limits.maxPrivateRooms) return null;
    return {
      reason: 'private-rooms',
      message: `your address already has ${e.privateRooms.size} private rooms open; close one first`,
      retryAfterSeconds: 30,
    };
  }

  /** Records a private room this address opened. */
  openedPrivate(key: string, roomId: string): void {
    this.entry(key).privateRooms.add(roomId);
  }

  /** Takes a `/rooms/stream` slot; returns its release, or null past the address' share. */
  openStream(key: string): (() => void) | null {
    const e = this.entry(key);
    if (e.streams >= this.limits.maxStreams) return null;
    e.streams++;
    let closed = false;
    return () => {
      if (closed) return;
      closed = true;
      e.streams--;
      this.sweep(key);
    };
  }

  /** Stops the lapse timers (shutdown). */
  close(): void {
    for (const [, lapse] of this.reserved.values()) clearTimeout(lapse);
    this.reserved.clear();
  }
}
