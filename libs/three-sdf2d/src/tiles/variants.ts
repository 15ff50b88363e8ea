/**
 * Shader-variant arithmetic, pure so it can be unit-tested: a variant is a vector of maximum object
 * counts, one per registered shape type (same order as the renderer's type list).
 */
export type Counts = readonly number[];

/** Smallest step ≥ n, or undefined when n exceeds every step. */
export function roundUp(n: number, steps: readonly number[]): number | undefined {
  let best: number | undefined;
  for (const s of steps) if (s >= n && (best === undefined || s < best)) best = s;
  return best;
}

/** Variant key used for caching, e.g. `"8,0,2"`. */
export function variantKey(counts: Counts): string {
  return counts.join(',');
}

/** True when every count fits. */
export function holds(variant: Counts, counts: Counts): boolean {
  for (let i = 0; i < counts.length; i++) if ((variant[i] ?? 0) < counts[i]!) return false;
  return true;
}

/** Cost model of a variant: uniform vectors it uploads and loops over. */
export function variantCost(variant: Counts, slots: readonly number[]): number {
  let c = 0;
  for (let i = 0; i < variant.length; i++) c += variant[i]! * slots[i]!;
  return c;
}

/** The cheapest variant among `available` that holds `counts`, or undefined. */
export function chooseVariant(
  counts: Counts,
  available: Iterable<Counts>,
  slots: readonly number[],
): Counts | undefined {
  let best: Counts | undefined;
  let bestCost = Number.POSITIVE_INFINITY;
  for (const v of available) {
    if (!holds(v, counts)) continue;
    const cost = variantCost(v, slots);
    if (cost < bestCost) {
      best = v;
      bestCost = cost;
    }
  }
  return best;
}

/** The variant made by rounding every count up to its type's steps; undefined if one does not fit. */
export function idealVariant(counts: Counts, steps: ReadonlyArray<readonly number[]>): number[] | undefined {
  const out: number[] = [];
  for (let i = 0; i < counts.length; i++) {
    const c = counts[i]!;
    const r = c === 0 ? 0 : roundUp(c, steps[i]!);
    if (r === undefined) return undefined;
    out.push(r);
  }
  return out;
}

/** Single-type variants: one per type and nonzero step, the set that is compiled up front. */
export function singleTypeVariants(steps: ReadonlyArray<readonly number[]>): number[][] {
  const out: number[][] = [];
  steps.forEach((s, i) => {
    for (const step of s) {
      if (step === 0) continue;
      const v = steps.map(() => 0);
      v[i] = step;
      out.push(v);
    }
  });
  return out;
}

/**
 * Splits one tile's per-type object lists into draws combined by a depth test (min of the fields).
 * Draw 0 carries every inverted type in full, because carving (−min) does not distribute over a min
 * of draws; it is drawn even when empty (it writes the clamp / solid value). Every other type is cut
 * into single-type chunks of at most `maxPerType`. Nothing is ever dropped.
 */
export function chunkLists(
  lists: ReadonlyArray<readonly number[]>,
  maxPerType: readonly number[],
  inverted: readonly boolean[],
): number[][][] {
  const empty = () => lists.map(() => [] as number[]);
  const first = empty();
  const draws: number[][][] = [first];
  lists.forEach((list, t) => {
    if (inverted[t]) {
      first[t] = [...list];
      return;
    }
    const size = Math.max(1, maxPerType[t] ?? 1);
    for (let start = 0; start < list.length; start += size) {
      const draw = empty();
      draw[t] = list.slice(start, start + size);
      draws.push(draw);
    }
  });
  return draws;
}
