import { Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { RotatedRectangle } from '../src/drawables/boxes.js';
import { Circle } from '../src/drawables/circles.js';
import type { Shape } from '../src/drawables/shape.js';
import { gridTiles } from '../src/tiles/binning.js';
import { type PlanInput, type PlannedTile, planTile } from '../src/tiles/plan.js';
import { TilePlanner } from '../src/tiles/tile-planner.js';
import { seededRandom } from './random.js';

const plain = (leaves: readonly PlannedTile[]) =>
  leaves.map((l) => ({
    tile: { ...l.tile },
    lists: l.lists.map((x) => [...x]),
    counts: [...l.counts],
    ideal: l.ideal && [...l.ideal],
    depth: l.depth,
  }));

function scene(seed: number, circles: number, boxes: number): Shape[][] {
  const rnd = seededRandom(seed);
  return [
    Array.from({ length: circles }, () => new Circle(new Vector2(rnd() * 800, rnd() * 450), 3 + rnd() * 20)),
    Array.from(
      { length: boxes },
      () =>
        new RotatedRectangle(
          new Vector2(rnd() * 800, rnd() * 450),
          new Vector2(2 + rnd() * 30, 2 + rnd() * 30),
          rnd() * 3,
        ),
    ),
  ];
}

describe('TilePlanner', () => {
  it('makes exactly the leaves, lists and variants of planTile over the grid, frame after frame', () => {
    const planner = new TilePlanner();
    const area = { x0: 0, y0: 0, x1: 800, y1: 450 };
    for (const [seed, circles, boxes, splitAbove, inverted] of [
      [1, 300, 40, 8, false],
      [2, 60, 0, 4, false],
      [3, 500, 100, Number.POSITIVE_INFINITY, false],
      [4, 200, 30, 8, true],
    ] as const) {
      const input: PlanInput = {
        objects: scene(seed, circles, boxes),
        clamp: 57,
        inverted: [false, inverted],
        steps: [
          [0, 1, 2, 4, 8, 16],
          [0, 1, 2, 4],
        ],
        maxSplits: 3,
        minTileSize: 6,
        splitAbove,
      };
      const expected: PlannedTile[] = [];
      for (const tile of gridTiles(area, 8, 8)) planTile(tile, input, expected);
      planner.plan(area, 8, input);
      expect(planner.count).toBe(expected.length);
      expect(plain(planner.leaves)).toEqual(plain(expected));
      expect(expected.some((l) => l.depth > 0)).toBe(
        splitAbove !== Number.POSITIVE_INFINITY || circles > 300,
      );
    }
  });

  it('reuses its leaf records and lists (no per-frame allocation once warm)', () => {
    const planner = new TilePlanner();
    const area = { x0: 0, y0: 0, x1: 800, y1: 450 };
    const objects = scene(9, 300, 0);
    const input: PlanInput = { objects, clamp: 57, steps: [[0, 1, 2, 4, 8]], maxSplits: 2, minTileSize: 6 };
    planner.plan(area, 4, input);
    const leaves = planner.leaves;
    const records = [...leaves];
    const lists = records.map((l) => l.lists[0]);
    (objects[0]![3] as Circle).center.x += 5;
    planner.plan(area, 4, input);
    expect(planner.leaves).toBe(leaves);
    const shared = Math.min(records.length, planner.count);
    for (let i = 0; i < shared; i++) {
      expect(planner.leaves[i]).toBe(records[i]);
      expect(planner.leaves[i]!.lists[0]).toBe(lists[i]);
    }
  });
});
