/**
 * Snapshot buffer for remote entities (the one interpolation: the game client draws other players
 * with it, and both lag-compensation harnesses, game-core's and the server room's, draw their target
 * with it): state patches are stamped on arrival, their arrival jitter is
 * smoothed, and entities are drawn `delayMs` in the past by interpolating between the two snapshots
 * around that moment. Pure (no Colyseus, no DOM) so it can be tested with synthetic latency.
 */

/** Numeric fields of one entity at one moment (position, angle, circles, health…). */
export type Sample = Readonly<Record<string, number>>;

/** One received state: entities by id. */
export interface Snapshot {
  /** Smoothed local time (ms) the server produced it, in the receiver's clock. */
  readonly time: number;
  readonly entities: ReadonlyMap<string, Sample>;
  /** Server tick of the state (`state.tick`), or NaN when unknown. */
  readonly tick: number;
}

/** Options of {@link SnapshotBuffer}. */
export interface SnapshotBufferOptions {
  /** How far in the past entities are drawn. @defaultValue 100 */
  delayMs?: number;
  /** Nominal time between patches. @defaultValue 50 (20 Hz) */
  intervalMs?: number;
  /** Snapshots kept. @defaultValue 32 */
  capacity?: number;
  /** Fields interpolated along the shortest arc (radians). @defaultValue ['angle'] */
  angleKeys?: readonly string[];
  /** Fields taken from the newer snapshot instead of blended (flags, counters). @defaultValue [] */
  stepKeys?: readonly string[];
  /** Longest extrapolation past the newest snapshot when patches are late. @defaultValue 100 */
  maxExtrapolateMs?: number;
  /** A jump of `x`/`y` longer than this between snapshots (respawn) is not blended. @defaultValue 400 */
  teleportDistance?: number;
}

const TAU = Math.PI * 2;

/** Shortest signed difference b − a of two angles, in (−π, π]. */
export function angleDelta(a: number, b: number): number {
  const d = (b - a) % TAU;
  return d > Math.PI ? d - TAU : d <= -Math.PI ? d + TAU : d;
}

export class SnapshotBuffer {
  readonly delayMs: number;
  readonly intervalMs: number;
  private readonly capacity: number;
  private readonly angleKeys: ReadonlySet<string>;
  private readonly stepKeys: ReadonlySet<string>;
  private readonly maxExtrapolateMs: number;
  private readonly teleportDistance: number;
  private readonly snapshots: Snapshot[] = [];
  /** One reused output record per entity id: blending allocates nothing once an entity was seen. */
  private readonly blended = new Map<string, Record<string, number>>();

  constructor(options: SnapshotBufferOptions = {}) {
    this.delayMs = options.delayMs ?? 100;
    this.intervalMs = options.intervalMs ?? 50;
    this.capacity = options.capacity ?? 32;
    this.angleKeys = new Set(options.angleKeys ?? ['angle']);
    this.stepKeys = new Set(options.stepKeys ?? []);
    this.maxExtrapolateMs = options.maxExtrapolateMs ?? 100;
    this.teleportDistance = options.teleportDistance ?? 400;
  }

  /** Number of snapshots held. */
  get size(): number {
    return this.snapshots.length;
  }

  /** Newest snapshot, if any. */
  get latest(): Snapshot | undefined {
    return this.snapshots[this.snapshots.length - 1];
  }

  /** Forgets everything (new round, reconnection). */
  clear(): void {
    this.snapshots.length = 0;
  }

  /**
   * Adds a snapshot received at `receivedAt` (ms). The stamp follows the nominal patch rhythm and
   * drifts toward arrival times by 10 % per patch, so network jitter does not reach the motion; it
   * never lies in the future of the arrival, and a long gap (pause, reconnect) resets it.
   */
  push(receivedAt: number, entities: ReadonlyMap<string, Sample>, tick = Number.NaN): void {
    const last = this.latest;
    let time = receivedAt;
    if (last) {
      const expected = last.time + this.intervalMs;
      const drift = receivedAt - expected;
      time =
        Math.abs(drift) > this.intervalMs * 4 ? receivedAt : Math.min(receivedAt, expected + drift * 0.1);
      if (time <= last.time) time = last.time + 1;
    }
    this.snapshots.push({ time, entities, tick });
    if (this.snapshots.length > this.capacity) this.snapshots.shift();
  }

  /**
   * Interpolated entities at `now − delayMs` into `out` (cleared first). Entities missing from the
   * older snapshot appear with the newer one; entities missing from the newer one are gone. The
   * samples are the buffer's own records, valid until the next call (copy what you keep).
   */
  sample(now: number, out: Map<string, Sample>): Map<string, Sample> {
    out.clear();
    const list = this.snapshots;
    const n = list.length;
    if (n === 0) return out;
    const t = now - this.delayMs;
    const newest = list[n - 1] as Snapshot;
    if (n === 1 || t >= newest.time) {
      const ahead = Math.min(Math.max(0, t - newest.time), this.maxExtrapolateMs);
      const older = n > 1 ? (list[n - 2] as Snapshot) : newest;
      const span = newest.time - older.time;
      const f = span > 0 ? 1 + ahead / span : 1;
      for (const [id, b] of newest.entities) {
        const a = older.entities.get(id);
        out.set(id, a ? this.blend(id, a, b, f) : b);
      }
      return this.prune(out);
    }
    let i = n - 2;
    while (i > 0 && (list[i] as Snapshot).time > t) i--;
    const a = list[i] as Snapshot;
    const b = list[i + 1] as Snapshot;
    const f = Math.min(1, Math.max(0, (t - a.time) / (b.time - a.time)));
    for (const [id, sb] of b.entities) {
      const sa = a.entities.get(id);
      out.set(id, sa ? this.blend(id, sa, sb, f) : sb);
    }
    return this.prune(out);
  }

  /**
   * Server tick shown at `now` (what {@link sample} draws), interpolated and extrapolated like the
   * entities; NaN before a snapshot with a tick. Sent with the input for lag compensation.
   */
  tickAt(now: number): number {
    const list = this.snapshots;
    const n = list.length;
    if (n === 0) return Number.NaN;
    const t = now - this.delayMs;
    const newest = list[n - 1] as Snapshot;
    if (n === 1 || t >= newest.time) {
      const older = n > 1 ? (list[n - 2] as Snapshot) : newest;
      const span = newest.time - older.time;
      const ahead = Math.min(Math.max(0, t - newest.time), this.maxExtrapolateMs);
      return span > 0 ? newest.tick + ((newest.tick - older.tick) * ahead) / span : newest.tick;
    }
    let i = n - 2;
    while (i > 0 && (list[i] as Snapshot).time > t) i--;
    const a = list[i] as Snapshot;
    const b = list[i + 1] as Snapshot;
    const f = Math.min(1, Math.max(0, (t - a.time) / (b.time - a.time)));
    return a.tick + (b.tick - a.tick) * f;
  }

  /** Forgets the records of entities that left, once they outnumber the present ones. */
  private prune(out: Map<string, Sample>): Map<string, Sample> {
    if (this.blended.size > 2 * out.size + 16)
      for (const id of this.blended.keys()) if (!out.has(id)) this.blended.delete(id);
    return out;
  }

  private blend(id: string, a: Sample, b: Sample, f: number): Sample {
    const jump = Math.hypot((b['x'] ?? 0) - (a['x'] ?? 0), (b['y'] ?? 0) - (a['y'] ?? 0));
    if (jump > this.teleportDistance) return b;
    let out = this.blended.get(id);
    if (out === undefined) {
      out = {};
      this.blended.set(id, out);
    }
    for (const key in b) {
      const vb = b[key] as number;
      const va = a[key];
      if (va === undefined || this.stepKeys.has(key)) out[key] = vb;
      else if (this.angleKeys.has(key)) out[key] = va + angleDelta(va, vb) * f;
      else out[key] = va + (vb - va) * f;
    }
    return out;
  }
}
