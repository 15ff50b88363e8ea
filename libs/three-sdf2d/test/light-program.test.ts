import { Color, Vector2 } from 'three';
import { describe, expect, it } from 'vitest';
import { ViewTransform } from '../src/coordinates.js';
import { builtinLightTypes } from '../src/lights/builtin.js';
import { LightBuffer } from '../src/lights/light-buffer.js';
import { LineLight } from '../src/lights/line-light.js';
import { CircleLight } from '../src/lights/point-lights.js';
import { SpotLight } from '../src/lights/spot-light.js';
import { lightFragmentShader, texelArguments } from '../src/shaders/light-sums-glsl.js';

const circle = builtinLightTypes.findIndex((t) => t.name === 'circleLight');
const spot = builtinLightTypes.findIndex((t) => t.name === 'spotLight');

describe('light program variants', () => {
  it('the program for every type dispatches on the type; a one-type variant has no branch', () => {
    const all = lightFragmentShader(builtinLightTypes, false);
    for (let i = 0; i < builtinLightTypes.length; i++) expect(all).toContain(`type == ${i}`);
    const one = lightFragmentShader(builtinLightTypes, false, [circle]);
    expect(one).not.toMatch(/type == \d/);
    expect(one).toContain('light_circleLight(');
    for (const t of builtinLightTypes)
      if (t.name !== 'circleLight') expect(one).not.toContain(`light_${t.name}(`);
    const two = lightFragmentShader(builtinLightTypes, false, [circle, spot]);
    expect(two).toContain(`type == ${circle}`);
    expect(two).toContain(`type == ${spot}`);
    expect(two.match(/type == \d/g)).toHaveLength(4); // radiance and shadow dispatch
  });

  it('a type reads only the texels its layout uses', () => {
    const circleType = builtinLightTypes[circle]!;
    const { declarations } = texelArguments(circleType.layout);
    // centre, colour, intensity: six floats in texels 1 and 2, whatever the stride of the mix.
    expect(declarations).toContain('L1 = lightTexel(base + 1)');
    expect(declarations).toContain('L2 = lightTexel(base + 2)');
    expect(declarations).not.toContain('L3');
  });

  it('the light buffer reports the types its lights use, ascending', () => {
    const buffer = new LightBuffer(builtinLightTypes);
    const view = new ViewTransform();
    view.size.set(200, 100);
    const settings = {
      lightCutoffDistance: 1000,
      tileMultiplier: 2,
      lightBinning: true,
      lightTileSplitThreshold: 16,
      maxLightTileSplits: 1,
    };
    const a = new SpotLight(new Vector2(50, 50), new Color(1, 1, 1), 20);
    const b = new CircleLight(new Vector2(20, 20), new Color(1, 1, 1), 20);
    buffer.update([a, b], view, settings);
    expect(buffer.present).toEqual([circle, spot].sort((x, y) => x - y));
    buffer.update([b], view, settings);
    expect(buffer.present).toEqual([circle]);
    const hidden = new LineLight(new Vector2(0, 0), new Vector2(10, 0));
    hidden.visible = false;
    buffer.update([b, hidden], view, settings);
    expect(buffer.present).toEqual([circle]);
    buffer.dispose();
  });
});
