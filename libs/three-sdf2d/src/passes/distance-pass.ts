import type { WebGLRenderer } from 'three';
import { BYTE_FIELD_KNEE } from '../shaders/distance-glsl.js';
import type { Rect } from '../tiles/binning.js';
import type { PlannedTile } from '../tiles/plan.js';
import { chooseVariant, chunkLists, idealVariant } from '../tiles/variants.js';
import type { DistancePlan } from './distance-plan.js';
import { DistancePrograms, type Variant } from './distance-programs.js';
import type { FieldTarget } from './field-target.js';
import { ObjectTexture } from './object-texture.js';
import { TileBatch } from './tile-batch.js';

const powerOfTwoAbove = (n: number) => (n <= 0 ? 0 : 2 ** Math.ceil(Math.log2(n)));
/** Pixel `px` of `size` as normalised device coordinates. */
const ndc = (px: number, size: number) => (2 * px) / size - 1;

/**
 * Pass 1: draws the memoised field of a {@link DistancePlan}. Each leaf tile takes the cheapest
 * compiled variant that holds its objects; a tile no compiled variant holds is cut into chunks
 * combined by the depth test (the distance is written as depth), so no object is ever dropped.
 * The tiles' object lists go into one object texture and every variant draws all its tiles in
 * one instanced draw: a frame costs one draw call per variant in use, not one per tile.
 */
export class DistancePass {
  readonly programs: DistancePrograms;
  /** Draw calls of the last {@link render}. */
  draws = 0;
  /** Tiles of the last {@link render} drawn in several chunks. */
  chunkedTiles = 0;
  /** Bytes of object and instance data the last {@link render} uploaded. */
  uploadedBytes = 0;
  private readonly objects = new ObjectTexture();
  private readonly batches = new Map<Variant, TileBatch>();
  /** The field's used size and the view area of the frame being planned (pixel rectangles of tiles). */
  private usedX = 1;
  private usedY = 1;
  /** The plan, field size and compiled-variant count the batches were last written for. */
  private lastPlan: DistancePlan | null = null;
  private lastReady = -1;
  /** Frames whose tiles were written (not reused) since construction. */
  written = 0;

  constructor(
    maxUniformVectors: number,
    /** Store the distance as companded 8-bit (no float render targets). */
    private readonly byteField = false,
    /** Also write each texel's emission (GI mode, float fields only). */
    emission = false,
  ) {
    this.programs = new DistancePrograms(maxUniformVectors, byteField, emission);
  }

  /** Factor that turns a stored field value back into world units (see the encodings). */
  get decodeScale(): number {
    const frame = this.programs.frame;
    return this.byteField ? BYTE_FIELD_KNEE * frame.clamp : 1 / frame.fieldScale;
  }

  /** Draws `plan` into the used part of `field` (renderer state: the field stays bound). */
  render(renderer: WebGLRenderer, plan: DistancePlan, field: FieldTarget): void {
    const programs = this.programs;
    const frame = programs.frame;
    const area = plan.area;
    frame.clamp = plan.clamp;
    // Half floats keep ~11 bits: scale the stored field so a view 1024 units wide stores world units.
    frame.fieldScale = 1024 / (area.x1 - area.x0);
    frame.setViewArea(area.x0, area.y0, area.x1, area.y1);
    frame.setSolidColor(plan.solidColor);
    frame.u_reliefSign.value = plan.worldInverted ? -1 : 1;

    let readyCount = 0;
    for (const v of programs.variants.values()) if (v.ready) readyCount++;
    if (
      plan === this.lastPlan &&
      readyCount === this.lastReady &&
      field.used.x === this.usedX &&
      field.used.y === this.usedY
    ) {
      // The planner handed back its last plan: the object texture and every batch already hold it.
      this.uploadedBytes = 0;
      this.drawBatches(renderer, field);
      return;
    }
    this.lastPlan = plan;
    this.lastReady = readyCount;
    this.written++;
    const types = programs.types;
    const steps = types.map((t) => programs.stepsOf(t));
    const ready: (readonly number[])[] = [];
    for (const v of programs.variants.values()) if (v.ready) ready.push(v.counts);
    const slots = types.map((t) => t.slots);
    const maxReady = types.map((_, t) => {
      let m = 0;
      for (const c of ready) if (c.every((k, i) => i === t || k === 0)) m = Math.max(m, c[t] ?? 0);
      return m > 0 ? m : Math.max(...steps[t]!);
    });
    // Chunks are combined by min, which a smooth union is not: a smooth type is never cut while
    // the uniform budget holds all of a tile's objects (one larger variant, compiled on demand).
    const budgetCounts = types.map((type) => 2 ** Math.floor(Math.log2(programs.uniformBudget / type.slots)));
    const chunkSizes = types.map((type, t) =>
      typeof type.combine === 'object' ? Math.max(maxReady[t]!, budgetCounts[t]!) : maxReady[t]!,
    );

    this.usedX = field.used.x;
    this.usedY = field.used.y;
    this.chunkedTiles = 0;
    this.objects.begin();
    for (const batch of this.batches.values()) batch.begin();
    for (const leaf of plan.leaves) {
      const solid = plan.hasInverted && leaf.counts.every((c, i) => !plan.inverted[i] || c === 0);
      const variant = this.pick(leaf, ready, slots, maxReady);
      if (variant) {
        this.addTile(variant, leaf.tile, leaf.lists, plan, solid);
        continue;
      }
      this.chunkedTiles++;
      const draws = chunkLists(leaf.lists, chunkSizes, plan.inverted);
      draws.forEach((lists, i) => {
        const counts = lists.map((l) => l.length);
        if (i === 0 && draws.length > 1 && !solid && counts.every((c) => c === 0)) return;
        // Odd counts round up to a power of two, within the budget, so few extra variants exist.
        const rounded = counts.map((c, t) => Math.max(c, Math.min(powerOfTwoAbove(c), budgetCounts[t]!)));
        const chunk = programs.variant(idealVariant(counts, steps) ?? rounded);
        this.addTile(chunk, leaf.tile, lists, plan, solid && i === 0);
      });
    }
    this.objects.upload(renderer);
    frame.u_objects.value = this.objects.texture;
    this.uploadedBytes = this.objects.uploadedBytes;
    this.drawBatches(renderer, field);
  }

  /** Draws every batch that holds tiles (one instanced draw each) into the field. */
  private drawBatches(renderer: WebGLRenderer, field: FieldTarget): void {
    const target = field.target;
    target.scissorTest = false;
    renderer.setRenderTarget(target);
    renderer.clear(false, true, false);
    this.draws = 0;
    for (const batch of this.batches.values()) {
      if (batch.count === 0) continue;
      batch.draw(renderer);
      this.uploadedBytes += batch.uploadedBytes;
      this.draws++;
    }
    target.scissor.set(0, 0, field.used.x, field.used.y);
  }

  /** Compiles every queued variant (see {@link DistancePrograms.compilePending}). */
  compile(renderer: WebGLRenderer, field: FieldTarget): Promise<void> {
    return this.programs.compilePending(renderer, field.target);
  }

  /** The leaf's ideal variant if compiled, else the cheapest compiled one that holds it. */
  private pick(
    leaf: PlannedTile,
    ready: readonly (readonly number[])[],
    slots: readonly number[],
    maxReady: readonly number[],
  ): Variant | undefined {
    if (!leaf.ideal) return undefined;
    const ideal = this.programs.variant(leaf.ideal);
    if (ideal.ready) return ideal;
    const alternative = chooseVariant(leaf.counts, ready, slots);
    if (alternative) return this.programs.variant(alternative);
    // Nothing compiled holds it: chunks of compiled sizes, unless some type has none compiled yet.
    return maxReady.every((m) => m > 0) ? undefined : ideal;
  }

  /**
   * Queues one tile (or chunk) for `variant`: its objects into the object texture, and an
   * instance covering the pixels whose centres lie inside it (shared edges never overlap).
   */
  private addTile(
    variant: Variant,
    tile: Rect,
    lists: ReadonlyArray<readonly number[]>,
    plan: DistancePlan,
    solid: boolean,
  ): void {
    const material = variant.material;
    const at = this.objects.reserve(material.blockTexels(lists));
    material.writeBlock(this.objects.data, at * 4, lists, plan.packed);
    let batch = this.batches.get(variant);
    if (!batch) {
      batch = new TileBatch(material);
      this.batches.set(variant, batch);
    }
    const area = plan.area;
    const sx = this.usedX / (area.x1 - area.x0);
    const sy = this.usedY / (area.y1 - area.y0);
    batch.push(
      ndc(Math.round((tile.x0 - area.x0) * sx), this.usedX),
      ndc(Math.round((tile.y0 - area.y0) * sy), this.usedY),
      ndc(Math.round((tile.x1 - area.x0) * sx), this.usedX),
      ndc(Math.round((tile.y1 - area.y0) * sy), this.usedY),
      at,
      solid,
    );
  }

  /** Frees every variant program its tile batches and the object texture (the field is the renderer's). */
  dispose(): void {
    this.programs.dispose();
    for (const batch of this.batches.values()) batch.dispose();
    this.batches.clear();
    this.objects.dispose();
  }
}
