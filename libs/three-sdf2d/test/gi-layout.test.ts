import { Color, Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { Circle } from '../src/drawables/circles.js';
import { EmitterTable, encodeEmitter } from '../src/gi/emitters.js';
import { GI_UNAVAILABLE_WARNING, GiState } from '../src/gi/gi-state.js';
import { cascadeCount, cascadeLayout, intervalStart } from '../src/gi/layout.js';

describe('cascade layout', () => {
  it('has 6–7 cascades at 1920×1080 and reaches past the diagonal', () => {
    for (const spacing of [1, 2]) {
      const l = cascadeLayout(1920, 1080, 1920, spacing);
      expect(l.count).toBeGreaterThanOrEqual(6);
      expect(l.count).toBeLessThanOrEqual(7);
      const diagonal = Math.hypot(1920, 1080);
      expect(intervalStart(l, l.count)).toBeGreaterThanOrEqual(diagonal - 1e-6);
      expect(intervalStart(l, l.count - 1)).toBeLessThan(diagonal);
    }
  });

  it('stretches cascade 0 up to two spacings when that saves a cascade, and still reaches the diagonal', () => {
    const diagonal = Math.hypot(1920, 1080);
    // 6 px: 6 cascades of interval 6 would overshoot; 5 of interval ≈ 6.46 end at the diagonal.
    const l = cascadeLayout(1920, 1080, 1920, 6);
    expect(l.count).toBe(5);
    expect(l.interval0).toBeGreaterThan(l.spacing0);
    expect(l.interval0).toBeLessThanOrEqual(2 * l.spacing0);
    expect(intervalStart(l, l.count)).toBeGreaterThanOrEqual(diagonal - 1e-6);
    // 2 px: one cascade fewer would need an interval of 3.2 spacings, so none is saved.
    const fine = cascadeLayout(1920, 1080, 1920, 2);
    expect(fine.interval0).toBe(fine.spacing0);
    expect(fine.count).toBe(cascadeCount(diagonal, 2));
  });

  it('makes probe grids whose blocks are whole at every cascade and cover the view', () => {
    const l = cascadeLayout(1600, 900, 800, 2);
    const block = 2 ** (l.count - 1);
    expect(l.probesX % block).toBe(0);
    expect(l.probesY % block).toBe(0);
    expect(l.probesX * l.spacing0).toBeGreaterThanOrEqual(1600);
    expect(l.probesY * l.spacing0).toBeGreaterThanOrEqual(900);
    // spacing in output pixels: 2 px = 4 world units here
    expect(l.spacing0).toBeCloseTo(4);
  });

  it('grows the spacing, not the grid, for huge views and rejects empty ones', () => {
    const l = cascadeLayout(100000, 100, 100000, 0.5);
    expect(l.probesX).toBeLessThanOrEqual(2048 + 2 ** (l.count - 1));
    expect(() => cascadeLayout(0, 100, 100, 2)).toThrow(/non-empty view/);
    expect(cascadeCount(10, 0)).toBe(1);
  });
});

describe('emitter table', () => {
  it('gives emissive shapes 1-based entries carried in the colour alpha, others none', () => {
    const table = new EmitterTable();
    table.begin();
    const dull = new Circle(new Vector2(), 1);
    const bright = new Circle(new Vector2(), 1, { emission: new Color(1, 0.5, 0), emissionIntensity: 3 });
    expect(table.add(dull)).toBe(0);
    expect(table.add(bright)).toBe(1);
    const data = table.texture.image.data as Float32Array;
    expect([...data.slice(0, 4)]).toEqual([3, 1.5, 0, 1]);
    expect(encodeEmitter(0.75, 0)).toBe(0.75);
    expect(encodeEmitter(1, 2)).toBe(9);
    expect(encodeEmitter(-1, 2)).toBe(-9);
  });

  it('grows past one row for a thousand emitters', () => {
    const table = new EmitterTable();
    table.begin();
    const c = new Circle(new Vector2(), 1, { emission: 0xffffff });
    for (let i = 0; i < 1000; i++) expect(table.add(c)).toBe(i + 1);
    table.end();
    expect(table.texture.image.height).toBeGreaterThanOrEqual(4);
    table.dispose();
  });
});

describe('GI state', () => {
  it('warns once and stays off without float targets', () => {
    const warnings: string[] = [];
    const state = new GiState(false, (m) => warnings.push(m));
    expect(state.needsRebuild(true)).toBe(false);
    expect(state.needsRebuild(true)).toBe(false);
    expect(state.built).toBe(false);
    expect(warnings).toEqual([GI_UNAVAILABLE_WARNING]);
  });

  it('asks for one rebuild per mode change', () => {
    const state = new GiState(true, () => undefined);
    expect(state.needsRebuild(false)).toBe(false);
    expect(state.needsRebuild(true)).toBe(true);
    expect(state.needsRebuild(true)).toBe(false);
    expect(state.needsRebuild(false)).toBe(true);
  });
});

describe('GI quality ladder', () => {
  it('coarsens the cascades on the way down and refines them on the way up', async () => {
    const { createQualityLadder, relativeCost } = await import('../src/runtime/quality-ladder.js');
    const { ladder, startLevel } = createQualityLadder({ giProbeSpacing: { start: 2, min: 1, max: 6 } });
    const spacings = ladder.map((l) => l.giProbeSpacing!);
    expect(spacings[startLevel]).toBe(2);
    expect(spacings[0]).toBeGreaterThan(spacings[startLevel]!);
    for (let i = 1; i < spacings.length; i++) expect(spacings[i]!).toBeLessThanOrEqual(spacings[i - 1]!);
    expect(Math.max(...spacings)).toBeLessThanOrEqual(6);
    expect(relativeCost(ladder[0]!)).toBeLessThan(relativeCost(ladder[ladder.length - 1]!));
    expect(createQualityLadder().ladder.every((l) => l.giProbeSpacing === undefined)).toBe(true);
  });
});
