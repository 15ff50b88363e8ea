import { RawShaderMaterial, type WebGLRenderer } from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import { BYTE_FIELD_KNEE } from '../shaders/distance-glsl.js';
import type { Rect } from '../tiles/binning.js';
import type { PlannedTile } from '../tiles/plan.js';
import { chooseVariant, chunkLists, idealVariant } from '../tiles/variants.js';
import type { DistancePlan } from './distance-plan.js';
import { DistancePrograms, type Variant } from './distance-programs.js';
import type { FieldTarget } from './field-target.js';

const powerOfTwoAbove = (n: number) => (n <= 0 ? 0 : 2 ** Math.ceil(Math.log2(n)));

/**
 * Pass 1: draws the memoised field of a {@link DistancePlan} tile by tile. Each leaf tile is one
 * full-screen-triangle draw cut to the tile by the scissor, with the cheapest compiled variant
 * that holds its objects; a tile no compiled variant holds is drawn in chunks combined by the depth
 * test (the distance is written as depth), so no object is ever dropped.
 */
export class DistancePass {
  readonly programs: DistancePrograms;
  /** Draw calls of the last {@link render}. */
  draws = 0;
  /** Tiles of the last {@link render} drawn in several chunks. */
  chunkedTiles = 0;
  private readonly quad = new FullScreenQuad(new RawShaderMaterial());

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

    const target = field.target;
    renderer.setRenderTarget(target);
    renderer.clear(false, true, false);
    target.scissorTest = true;
    this.draws = 0;
    this.chunkedTiles = 0;
    for (const leaf of plan.leaves) {
      this.scissorTo(leaf.tile, area, field);
      renderer.setRenderTarget(target);
      const solid = plan.hasInverted && leaf.counts.every((c, i) => !plan.inverted[i] || c === 0);
      const variant = this.pick(leaf, ready, slots, maxReady);
      if (variant) {
        this.drawTile(renderer, variant, leaf.lists, plan, solid);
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
        this.drawTile(renderer, chunk, lists, plan, solid && i === 0);
      });
    }
    target.scissorTest = false;
    target.scissor.set(0, 0, field.used.x, field.used.y);
    renderer.setRenderTarget(target);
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

  /** Pixel rectangle of world tile `tile`: pixels whose centres lie inside it (shared edges never overlap). */
  private scissorTo(tile: Rect, area: Rect, field: FieldTarget): void {
    const sx = field.used.x / (area.x1 - area.x0);
    const sy = field.used.y / (area.y1 - area.y0);
    const x0 = Math.round((tile.x0 - area.x0) * sx);
    const x1 = Math.round((tile.x1 - area.x0) * sx);
    const y0 = Math.round((tile.y0 - area.y0) * sy);
    const y1 = Math.round((tile.y1 - area.y0) * sy);
    field.target.scissor.set(x0, y0, x1 - x0, y1 - y0);
  }

  private drawTile(
    renderer: WebGLRenderer,
    variant: Variant,
    lists: ReadonlyArray<readonly number[]>,
    plan: DistancePlan,
    solid: boolean,
  ): void {
    const material = variant.material;
    this.programs.frame.solid = solid;
    for (let t = 0; t < variant.counts.length; t++) {
      if ((variant.counts[t] ?? 0) > 0) material.setObjects(t, lists[t] ?? [], plan.packed[t]!);
    }
    material.uniformsNeedUpdate = true;
    this.quad.material = material;
    this.quad.render(renderer);
    this.draws++;
  }

  /** Frees every variant program (the placeholder material never drew; the field is the renderer's). */
  dispose(): void {
    this.programs.dispose();
    this.quad.dispose();
  }
}
