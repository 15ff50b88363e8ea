/**
 * The last frame's copy of some numbers, to tell whether this frame's are the same (and so
 * whether derived work — binning, uploads — can be skipped). Grows, never shrinks; comparing and
 * storing allocate nothing in the steady state.
 */
export class Snapshot {
  private held: Float64Array;
  private length = -1;

  constructor(capacity = 16) {
    this.held = new Float64Array(capacity);
  }

  /**
   * True when `values[0, length)` equal the stored ones (compared as float64, so −0 equals 0 and a
   * NaN never equals itself: the caller redoes its work). Stores them otherwise.
   */
  same(values: ArrayLike<number>, length: number): boolean {
    const held = this.held;
    if (length === this.length) {
      let i = 0;
      while (i < length && values[i] === held[i]) i++;
      if (i === length) return true;
    }
    if (held.length < length) this.held = new Float64Array(Math.max(length, 2 * held.length));
    for (let i = 0; i < length; i++) this.held[i] = values[i]!;
    this.length = length;
    return false;
  }

  /** Forgets the stored numbers: the next {@link same} is false. */
  reset(): void {
    this.length = -1;
  }
}
