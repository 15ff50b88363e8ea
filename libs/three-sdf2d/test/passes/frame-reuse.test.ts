import type { WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { builtinLightTypes } from '../../src/lights/builtin.js';
import { LightBuffer } from '../../src/lights/light-buffer.js';
import { Snapshot } from '../../src/lights/snapshot.js';
import { DistancePass } from '../../src/passes/distance-pass.js';
import { DistancePlanner } from '../../src/passes/distance-plan.js';
import { FieldTarget } from '../../src/passes/field-target.js';
import { defaultSettings } from '../../src/settings.js';
import { benchScene } from '../bench/scenes.js';

/** A renderer that counts draws and object-texture row uploads (no GL behind it). */
function fakeRenderer() {
  const counts = { draws: 0, rowUploads: 0 };
  const gl = { TEXTURE_2D: 1, texSubImage2D: () => counts.rowUploads++, pixelStorei: () => undefined };
  const renderer = {
    initTexture: () => undefined,
    getContext: () => gl,
    properties: { get: () => ({ __webglTexture: {} }) },
    state: { bindTexture: () => undefined },
    render: () => counts.draws++,
    setRenderTarget: () => undefined,
    clear: () => undefined,
  };
  return { renderer: renderer as unknown as WebGLRenderer, counts };
}

function fieldSetup() {
  const pass = new DistancePass(1024);
  const planner = new DistancePlanner(pass.programs);
  const field = new FieldTarget(false, false);
  field.resize(240, 135);
  return { pass, planner, field, settings: defaultSettings() };
}

describe('a static frame plans, writes and bins nothing new', () => {
  it('the planner hands back the same plan until a shape, the view or a tile setting changes', () => {
    const s = benchScene(300, 0, 50, 480, 270);
    const { planner, field, settings } = fieldSetup();
    const first = planner.plan(s.shapes, s.view, settings, field.used.x);
    const { leaves, packed } = first;
    for (let f = 0; f < 5; f++) {
      const again = planner.plan(s.shapes, s.view, settings, field.used.x);
      expect(again).toBe(first);
      expect(again.leaves).toBe(leaves);
      expect(again.packed).toBe(packed);
    }
    expect(planner.planned).toBe(1);
    s.shapes[7]!.center.x += 0.25;
    const moved = planner.plan(s.shapes, s.view, settings, field.used.x);
    expect(moved).not.toBe(first);
    expect(planner.planned).toBe(2);
    s.view.bottomLeft.x += 1;
    expect(planner.plan(s.shapes, s.view, settings, field.used.x)).not.toBe(moved);
    const panned = planner.plan(s.shapes, s.view, settings, field.used.x);
    expect(planner.plan(s.shapes, s.view, { ...settings, tileSplitThreshold: 4 }, field.used.x)).not.toBe(
      panned,
    );
    s.shapes[3]!.visible = false;
    expect(planner.plan(s.shapes, s.view, settings, field.used.x).stats.shapes).toBe(299);
    expect(planner.planned).toBe(5);
  });

  it('the distance pass redraws a reused plan without writing its tiles or uploading a byte', () => {
    const s = benchScene(300, 0, 50, 480, 270);
    const { pass, planner, field, settings } = fieldSetup();
    for (const v of pass.programs.variants.values()) v.ready = true;
    const f = fakeRenderer();
    pass.render(f.renderer, planner.plan(s.shapes, s.view, settings, field.used.x), field);
    expect(pass.uploadedBytes).toBeGreaterThan(0);
    const draws = pass.draws;
    for (let n = 0; n < 3; n++) {
      const rows = f.counts.rowUploads;
      const before = f.counts.draws;
      pass.render(f.renderer, planner.plan(s.shapes, s.view, settings, field.used.x), field);
      expect(pass.uploadedBytes).toBe(0);
      expect(f.counts.rowUploads).toBe(rows);
      expect(pass.draws).toBe(draws);
      expect(f.counts.draws - before).toBe(draws);
    }
    expect(pass.written).toBe(1);
    s.shapes[0]!.radius += 3;
    pass.render(f.renderer, planner.plan(s.shapes, s.view, settings, field.used.x), field);
    expect(pass.written).toBe(2);
    expect(pass.uploadedBytes).toBeGreaterThan(0);
  });

  it('the light buffer bins and uploads unchanged lights once, reusing its arrays', () => {
    const s = benchScene(0, 256, 50, 480, 270);
    const lights = new LightBuffer(builtinLightTypes);
    const settings = defaultSettings();
    lights.update(s.lights, s.view, settings);
    const { data, list, tiles } = lights;
    const { header, list: run } = lights.tiling;
    const versions = [data.version, list.version, tiles.version];
    const max = lights.tiling.maxPerTile;
    for (let f = 0; f < 4; f++) lights.update(s.lights, s.view, settings);
    expect(lights.builds).toBe(1);
    expect([lights.data, lights.list, lights.tiles]).toEqual([data, list, tiles]);
    expect(lights.tiling.header).toBe(header);
    expect(lights.tiling.list).toBe(run);
    expect([data.version, list.version, tiles.version]).toEqual(versions);
    expect(lights.tiling.maxPerTile).toBe(max);
    // A shadow flag re-uploads the data but leaves the bins (reaches stand); a move re-bins.
    s.lights[5]!.castShadows = false;
    lights.update(s.lights, s.view, settings);
    expect(data.version).toBe(versions[0]! + 1);
    expect(lights.builds).toBe(1);
    s.lights[5]!.center.x += 40;
    lights.update(s.lights, s.view, settings);
    expect(lights.builds).toBe(2);
    expect(list.version).toBe(versions[1]! + 1);
  });
});

describe('Snapshot', () => {
  it('is the same only for equal numbers of equal length, and forgets on reset', () => {
    const snap = new Snapshot(2);
    expect(snap.same([1, 2, 3], 3)).toBe(false);
    expect(snap.same([1, 2, 3], 3)).toBe(true);
    expect(snap.same([1, 2, 3, 4], 3)).toBe(true);
    expect(snap.same([1, 2], 2)).toBe(false);
    expect(snap.same([1, 5], 2)).toBe(false);
    expect(snap.same([Number.NaN], 1)).toBe(false);
    expect(snap.same([Number.NaN], 1)).toBe(false);
    expect(snap.same([0], 1)).toBe(false);
    snap.reset();
    expect(snap.same([0], 1)).toBe(false);
    expect(snap.same([0], 1)).toBe(true);
  });
});
