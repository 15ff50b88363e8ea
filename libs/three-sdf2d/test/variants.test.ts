import { describe, expect, it } from 'vitest';
import {
  chooseVariant,
  chunkLists,
  holds,
  idealVariant,
  roundUp,
  singleTypeVariants,
  variantCost,
} from '../src/tiles/variants.js';

describe('variant choice', () => {
  it('rounds counts up to the next step', () => {
    expect(roundUp(0, [0, 1, 2, 4, 8])).toBe(0);
    expect(roundUp(3, [0, 1, 2, 4, 8])).toBe(4);
    expect(roundUp(8, [8, 0, 4])).toBe(8);
    expect(roundUp(9, [0, 1, 2, 4, 8])).toBeUndefined();
    expect(
      idealVariant(
        [3, 0, 1],
        [
          [0, 2, 4],
          [0, 1],
          [0, 8],
        ],
      ),
    ).toEqual([4, 0, 8]);
    expect(
      idealVariant(
        [5, 0],
        [
          [0, 2, 4],
          [0, 1],
        ],
      ),
    ).toBeUndefined();
  });

  it('picks the cheapest variant that holds every count', () => {
    const slots = [2, 5];
    const available = [
      [16, 0],
      [4, 4],
      [8, 2],
      [2, 8],
    ];
    expect(chooseVariant([3, 1], available, slots)).toEqual([8, 2]); // cost 26 < 28 ([4,4])
    expect(chooseVariant([3, 3], available, slots)).toEqual([4, 4]);
    expect(chooseVariant([10, 0], available, slots)).toEqual([16, 0]);
    expect(chooseVariant([10, 1], available, slots)).toBeUndefined();
    expect(holds([4, 4], [4, 4])).toBe(true);
    expect(holds([4], [4, 1])).toBe(false);
    expect(variantCost([3, 2], slots)).toBe(16);
  });

  it('lists the single-type variants compiled up front', () => {
    expect(
      singleTypeVariants([
        [0, 1, 4],
        [0, 2],
      ]),
    ).toEqual([
      [1, 0],
      [4, 0],
      [0, 2],
    ]);
  });
});

describe('chunkLists', () => {
  it('puts every object in exactly one draw, inverted types whole in draw 0', () => {
    const lists = [Array.from({ length: 23 }, (_, i) => i), [0, 1, 2], [5, 6, 7, 8, 9]];
    const draws = chunkLists(lists, [8, 2, 2], [false, false, true]);
    expect(draws[0]![2]).toEqual([5, 6, 7, 8, 9]);
    const seen = lists.map(() => [] as number[]);
    for (const d of draws) {
      d.forEach((l, t) => {
        seen[t]!.push(...l);
        if (t !== 2) expect(l.length).toBeLessThanOrEqual([8, 2][t]!);
      });
      // Chunks beyond draw 0 hold one type each (ready single-type variants serve them).
      if (d !== draws[0]) expect(d.filter((l) => l.length > 0)).toHaveLength(1);
    }
    seen.forEach((s, t) => {
      expect(s.sort((a, b) => a - b)).toEqual(lists[t]);
    });
    expect(draws).toHaveLength(1 + 3 + 2);
  });
});
