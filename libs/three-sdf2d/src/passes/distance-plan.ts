import type { ViewTransform } from '../coordinates.js';
import type { ShapeDescriptor } from '../drawables/descriptor.js';
import type { Shape } from '../drawables/shape.js';
import { type EmitterTable, encodeEmitter } from '../gi/emitters.js';
import { HAS_HEIGHT, HAS_RELIEF, packProperties, packShapeColor } from '../pack.js';
import type { SdfSettings } from '../settings.js';
import { gridTiles, type Rect } from '../tiles/binning.js';
import { type PlannedTile, planTile } from '../tiles/plan.js';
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
    const leaves: PlannedTile[] = [];
    for (const tile of gridTiles(area, n, n)) planTile(tile, input, leaves);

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
    return {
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
  }
}
