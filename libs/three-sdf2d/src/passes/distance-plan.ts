import type { ViewTransform } from '../coordinates.js';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import type { Shape } from '../drawables/shape.js';
import { type EmitterTable, encodeEmitter } from '../gi/emitters.js';
import { HAS_HEIGHT, HAS_RELIEF, packProperties, packShapeColor } from '../pack.js';
import type { SdfSettings } from '../settings.js';
import type { Rect } from '../tiles/binning.js';
import type { PlannedTile } from '../tiles/plan.js';
import { TilePlanner } from '../tiles/tile-planner.js';
import type { DistancePrograms } from './distance-programs.js';

/** Tile numbers of a plan (copied into the renderer's stats). */
export interface DistancePlanStats {
  shapes: number;
  tiles: number;
  tilesDrawn: number;
  splitTiles: number;
  averageObjectsPerTile: number;
  maxObjectsPerTile: number;
}

/** One frame of the distance pass: packed objects per type and the leaf tiles that draw them. */
export interface DistancePlan {
  /** World rectangle of the view (what the field covers). */
  readonly area: Rect;
  /** Field clamp distance D in world units. */
  readonly clamp: number;
  /** Per type: packed object blocks in view space (colour slot first). */
  readonly packed: readonly Float32Array[];
  /** Per type: combined by −min (carves solid). */
  readonly inverted: readonly boolean[];
  /** Some inverted object is visible: tiles without one are solid wall. */
  readonly hasInverted: boolean;
  /** Colour of solid tiles: the first inverted shape's, else the first shape's (packed). */
  readonly solidColor: Float32Array;
  /** Some visible shape has a relief (the shading then reads the relief field). */
  readonly relief: boolean;
  /** Some visible shape has a finite height (shadow traces then read it). */
  readonly heights: boolean;
  /** `settings.isWorldInverted`: solid is where the field is positive. */
  readonly worldInverted: boolean;
  readonly leaves: readonly PlannedTile[];
  readonly stats: DistancePlanStats;
}

/**
 * Turns the visible shapes into a {@link DistancePlan}: packs them per type (float64 → view space),
 * then bins them into a grid of tiles split where crowded (tiles/plan.ts). Buffers are reused.
 */
export class DistancePlanner {
  private packed: Float32Array[] = [];
  private byType: Shape[][] = [];
  private readonly solidColor = new Float32Array([1, 1, 1, 1]);
  /** The last plan and what it was made from: an unchanged frame returns it as it is. */
  private last: DistancePlan | null = null;
  private readonly lastPacked: Float32Array[] = [];
  private readonly lastCounts: number[] = [];
  private readonly lastKey = new Float64Array(10);
  private readonly key = new Float64Array(10);
  /** Bins and splits the tiles (its leaves are reused: a plan is valid until the next one). */
  private readonly tiles = new TilePlanner();
  /** Plans made (not reused) since construction. */
  planned = 0;

  constructor(private readonly programs: DistancePrograms) {}

  /** Plans `shapes` for `view` drawn `fieldWidth` texels wide. */
  plan(
    shapes: Iterable<Shape>,
    view: ViewTransform,
    settings: SdfSettings,
    fieldWidth: number,
    /** GI mode: emissive shapes get an entry here, carried in their packed colour. */
    emitters: EmitterTable | null = null,
  ): DistancePlan {
    const types = this.programs.types;
    for (const list of this.byType) list.length = 0;
    for (const shape of shapes) {
      if (!shape.visible) continue;
      const t = this.programs.register(shape.descriptor as ShapeDescriptor);
      while (this.byType.length <= t) this.byType.push([]);
      this.byType[t]!.push(shape);
    }
    while (this.byType.length < types.length) this.byType.push([]);
    let hasInverted = false;
    let flags = 0;
    let wall: Shape | undefined;
    types.forEach((type, t) => {
      const list = this.byType[t]!;
      const stride = type.slots * 4;
      const current = this.packed[t];
      if (!current || current.length < list.length * stride)
        this.packed[t] = new Float32Array(Math.max(list.length, 16) * stride * 2);
      const out = this.packed[t]!;
      for (let i = 0; i < list.length; i++) {
        flags |= packShapeColor(list[i]!, out, i * stride);
        if (emitters) out[i * stride + 1] = encodeEmitter(out[i * stride + 1]!, emitters.add(list[i]!));
        packProperties(type.layout, list[i]!, view, out, i * stride);
      }
      if (list.length === 0) return;
      if (type.combine === 'inverted' && !hasInverted) {
        hasInverted = true;
        wall = list[0];
      }
      wall ??= list[0];
    });
    if (wall) packShapeColor(wall, this.solidColor, 0);

    const diagonal = Math.hypot(view.size.x, view.size.y);
    const clamp = settings.fieldClampDistance > 0 ? settings.fieldClampDistance : diagonal / 16;
    const area = {
      x0: view.bottomLeft.x,
      y0: view.bottomLeft.y,
      x1: view.bottomLeft.x + view.size.x,
      y1: view.bottomLeft.y + view.size.y,
    };
    const n = Math.max(1, Math.round(settings.tileMultiplier));
    if (this.unchanged(area, clamp, n, settings, fieldWidth, types.length)) return this.last!;
    const inverted = types.map((t) => t.combine === 'inverted');
    const input = {
      objects: this.byType,
      clamp,
      inverted,
      steps: types.map((t) => this.programs.stepsOf(t)),
      maxSplits: Math.max(0, Math.round(settings.maxTileSplits)),
      // A tile is never split below 8 field texels: the draw would cost more than it saves.
      minTileSize: (view.size.x / Math.max(1, fieldWidth)) * 8,
      splitAbove: settings.tileSplitThreshold,
    };
    this.tiles.plan(area, n, input);
    const leaves = this.tiles.leaves;

    let total = 0;
    let max = 0;
    let split = 0;
    for (const leaf of leaves) {
      let count = 0;
      for (const c of leaf.counts) count += c;
      total += count;
      max = Math.max(max, count);
      if (leaf.depth > 0) split++;
    }
    this.planned++;
    this.last = {
      area,
      clamp,
      packed: this.packed,
      inverted,
      hasInverted,
      solidColor: this.solidColor,
      relief: (flags & HAS_RELIEF) !== 0,
      heights: (flags & HAS_HEIGHT) !== 0,
      worldInverted: settings.isWorldInverted,
      leaves,
      stats: {
        shapes: this.byType.reduce((a, l) => a + l.length, 0),
        tiles: n * n,
        tilesDrawn: leaves.length,
        splitTiles: split,
        averageObjectsPerTile: leaves.length > 0 ? total / leaves.length : 0,
        maxObjectsPerTile: max,
      },
    };
    return this.last;
  }

  /**
   * True when this frame's packed objects, view and tile settings equal the last plan's (then
   * its tiles are still exact: bounds are functions of the packed properties). Remembers them
   * otherwise. A static scene is so planned once.
   */
  private unchanged(
    area: Rect,
    clamp: number,
    n: number,
    settings: SdfSettings,
    fieldWidth: number,
    types: number,
  ): boolean {
    const key = this.key;
    key[0] = area.x0;
    key[1] = area.y0;
    key[2] = area.x1;
    key[3] = area.y1;
    key[4] = clamp;
    key[5] = n;
    key[6] = settings.maxTileSplits;
    key[7] = settings.tileSplitThreshold;
    key[8] = fieldWidth;
    key[9] = (settings.isWorldInverted ? 1 : 0) + 2 * types;
    let same = this.last !== null && this.lastCounts.length === types;
    for (let i = 0; same && i < key.length; i++) same = key[i] === this.lastKey[i];
    for (let t = 0; same && t < types; t++) {
      const count = this.byType[t]!.length;
      if (count !== this.lastCounts[t]) same = false;
      const size = count * this.programs.types[t]!.slots * 4;
      const now = this.packed[t]!;
      const was = this.lastPacked[t]!;
      for (let i = 0; same && i < size; i++) same = now[i] === was[i];
    }
    if (same) return true;
    this.lastKey.set(key);
    this.lastCounts.length = types;
    for (let t = 0; t < types; t++) {
      const count = this.byType[t]!.length;
      this.lastCounts[t] = count;
      const size = count * this.programs.types[t]!.slots * 4;
      if ((this.lastPacked[t]?.length ?? -1) < size)
        this.lastPacked[t] = new Float32Array(this.packed[t]!.length);
      this.lastPacked[t]!.set(this.packed[t]!.subarray(0, size));
    }
    return false;
  }
}
