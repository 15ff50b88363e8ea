import type { Character } from './character.js';

/** Numbers stored per character and tick: x, y of the head and both feet. */
const STRIDE = 6;

/** One character's ring: the tick each slot holds (−1: none) and its circle centres. */
interface Ring {
  readonly ticks: Float64Array;
  readonly circles: Float64Array;
  newest: number;
}

/**
 * Where every living character's circles were over the last `capacity` ticks: the server's memory
 * for lag compensation (a shot is tested against the targets as its shooter saw them). A ring per
 * character, written once per step; a dead character is not written, so it cannot be hit in the
 * past either. About 50 ticks × 6 numbers per character (250 ms at 200 Hz).
 *
 * @example
 * ```ts
 * const history = new PoseHistory(51);
 * history.record(sim.tick, sim.characters); // after each step
 * const out = new Float64Array(6);
 * if (history.at('bob', sim.tick - 30, out)) console.log('head then at', out[0], out[1]);
 * ```
 */
export class PoseHistory {
  private readonly rings = new Map<string, Ring>();
  private lastPrune = 0;

  constructor(readonly capacity: number) {
    if (!(capacity >= 1)) throw new Error(`game-core: history capacity must be ≥ 1, got ${capacity}`);
  }

  /** Stores the circles of each living character as they are at `tick`. */
  record(tick: number, characters: readonly Character[]): void {
    const slot = tick % this.capacity;
    for (const ch of characters) {
      if (!ch.alive) continue;
      let ring = this.rings.get(ch.id);
      if (ring === undefined) {
        ring = {
          ticks: new Float64Array(this.capacity).fill(-1),
          circles: new Float64Array(this.capacity * STRIDE),
          newest: tick,
        };
        this.rings.set(ch.id, ring);
      }
      ring.ticks[slot] = tick;
      ring.newest = tick;
      const at = slot * STRIDE;
      const [head, left, right] = ch.circles;
      ring.circles[at] = head.x;
      ring.circles[at + 1] = head.y;
      ring.circles[at + 2] = left.x;
      ring.circles[at + 3] = left.y;
      ring.circles[at + 4] = right.x;
      ring.circles[at + 5] = right.y;
    }
    // Characters that left (or stayed dead) for a whole ring are forgotten.
    if (tick - this.lastPrune >= this.capacity) {
      this.lastPrune = tick;
      for (const [id, ring] of this.rings) if (tick - ring.newest >= this.capacity) this.rings.delete(id);
    }
  }

  /**
   * Copies the circle centres of `id` at `tick` (head x, y, left foot x, y, right foot x, y) into
   * `out`; false when that tick is not held (too old, in the future, or the character was dead).
   */
  at(id: string, tick: number, out: Float64Array): boolean {
    const ring = this.rings.get(id);
    if (ring === undefined || tick < 0) return false;
    const slot = tick % this.capacity;
    if (ring.ticks[slot] !== tick) return false;
    const at = slot * STRIDE;
    for (let i = 0; i < STRIDE; i++) out[i] = ring.circles[at + i] as number;
    return true;
  }

  /** Forgets everything (a new round). */
  clear(): void {
    this.rings.clear();
  }
}
