// Smoke tests of the frame's stages, each made through the backend seam and run on its own with
// hand-made inputs (e2e/tests/sdf-stages.spec.ts drives it via window.stages). The stages are
// internal: this page imports them from the package's source.
import * as THREE from 'three';
import { Circle, CircleLight, defaultSettings } from 'three-sdf2d';
import { webglBackend } from '../../../libs/three-sdf2d/src/backend.ts';
import { ViewTransform } from '../../../libs/three-sdf2d/src/coordinates.ts';
import { EmitterTable } from '../../../libs/three-sdf2d/src/gi/emitters.ts';
import { builtinLightTypes } from '../../../libs/three-sdf2d/src/lights/builtin.ts';
import type { FieldStage } from '../../../libs/three-sdf2d/src/passes/field-stage.ts';
import type { LightSumsPass } from '../../../libs/three-sdf2d/src/passes/light-sums-pass.ts';
import { emptyStats } from '../../../libs/three-sdf2d/src/settings.ts';

const SIZE = 64;
const canvas = document.createElement('canvas');
document.body.appendChild(canvas);
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(SIZE, SIZE, false);
renderer.autoClear = false;

const view = new ViewTransform();
view.size.set(SIZE, SIZE);
view.displaySize.set(SIZE, SIZE);
const settings = {
  ...defaultSettings(),
  backgroundColor: new THREE.Color(1, 1, 1),
  ambientLight: new THREE.Color(0, 0, 0),
};
const circle = new Circle(new THREE.Vector2(32, 32), 10, {
  color: new THREE.Color(1, 0, 0),
  emission: 0xffffff,
  emissionIntensity: 4,
});
const light = new CircleLight(new THREE.Vector2(10, 32), new THREE.Color(1, 1, 1), 300);
const options = { maxUniforms: renderer.capabilities.maxFragmentUniforms, byteField: false, paletteSize: 16 };

/** Builds the field stage and draws the circle. */
async function field(emission: boolean) {
  const stage = webglBackend.createField({
    ...options,
    emission,
    types: [circle.descriptor],
    onCompiled: () => undefined,
  });
  await stage.compile(renderer);
  const out = stage.createOutput();
  const emitters = emission ? new EmitterTable() : null;
  const input = {
    shapes: [circle],
    view,
    settings,
    width: SIZE,
    height: SIZE,
    emitters,
    stats: emptyStats(),
  };
  stage.render(renderer, input, out);
  return { stage, out, emitters, input };
}

async function lightSums(f: Awaited<ReturnType<typeof field>>, lights: CircleLight[]) {
  const stage = webglBackend.createLightSums({ types: builtinLightTypes });
  await stage.compile(renderer);
  const out = stage.createOutput();
  stage.render(renderer, { field: f.out, lights, view, settings, width: SIZE, height: SIZE }, out);
  return { stage, out };
}

const halfAt = (target: THREE.WebGLRenderTarget, x: number, y: number, index: number) => {
  const px = new Uint16Array(4);
  renderer.readRenderTargetPixels(target, x, y, 1, 1, px, undefined, index);
  return THREE.DataUtils.fromHalfFloat(px[0]!);
};

/** Shades into the canvas (GI light or none) and returns the red channel at two points. */
async function shade(emission: boolean, withGi: boolean) {
  const f = await field(emission);
  const s = await lightSums(f, [light]);
  const gi = withGi ? webglBackend.createGi() : null;
  const giOut = gi?.createOutput() ?? null;
  if (gi && giOut) {
    await gi.compile(renderer);
    gi.render(
      renderer,
      { field: f.out, lightSums: s.out, outputWidth: SIZE, viewOrigin: view.bottomLeft, settings },
      giOut,
    );
  }
  const stage = webglBackend.createShading({ types: builtinLightTypes });
  await stage.compile(renderer);
  const input = {
    field: f.out,
    lightSums: s.out,
    gi: giOut,
    settings,
    viewWidth: SIZE,
    outputWidth: SIZE,
    outputHeight: SIZE,
    scale: 1,
    encodeSrgb: false,
  };
  renderer.setRenderTarget(null);
  renderer.clear();
  stage.render(renderer, input, null);
  const gl = renderer.getContext();
  const px = new Uint8Array(4);
  const at = (x: number, y: number) => {
    gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
    return [px[0]!, px[1]!, px[2]!];
  };
  // Near the light, behind the circle and as far from the light in the open; the floor below the circle.
  const result = {
    draws: stage.draws,
    giDraws: gi?.draws ?? 0,
    nearLight: at(14, 32),
    shadowed: at(46, 32),
    open: at(28, 63),
    floor: at(32, 8),
    giTexture: giOut !== null && giOut.texture !== null,
    giUvScale: giOut ? [giOut.uvScale.x, giOut.uvScale.y] : [],
  };
  for (const x of [f.stage, s.stage, gi, stage]) x?.dispose();
  f.emitters?.dispose();
  return result;
}

const smoke: Record<string, () => Promise<object>> = {
  async field() {
    const f = await field(false);
    const target = (f.stage as FieldStage).field.target;
    const px = new Uint8Array(4);
    const colourAt = (x: number, y: number) => {
      renderer.readRenderTargetPixels(target, x, y, 1, 1, px, undefined, 0);
      return [...px];
    };
    const result = {
      draws: f.stage.draws,
      used: [f.out.used.x, f.out.used.y],
      centre: colourAt(32, 32),
      clamp: f.out.clampDistance,
      distanceCentre: halfAt(target, 32, 32, 1) * f.out.decodeScale,
      distanceInside: halfAt(target, 40, 32, 1) * f.out.decodeScale,
      distanceOutside: halfAt(target, 44, 32, 1) * f.out.decodeScale,
      uploadedFirst: f.stage.uploadedBytes,
    };
    f.stage.render(renderer, f.input, f.out);
    const uploadedSecond = f.stage.uploadedBytes;
    f.stage.dispose();
    return { ...result, uploadedSecond };
  },
  async lightSums() {
    const f = await field(false);
    const lit = await lightSums(f, [light]);
    const target = (lit.stage as LightSumsPass).target;
    const sx = (px: number) => Math.floor((px * lit.out.used.x) / SIZE);
    const result = {
      draws: lit.stage.draws,
      empty: lit.out.empty,
      drawn: lit.stage.lights.drawn,
      sumsUsed: [lit.out.used.x, lit.out.used.y],
      // The sums run at shadowScale of the lighting resolution: texel = pixel × used / SIZE.
      nearLight: halfAt(target, sx(14), sx(32), 0),
      // 36 px from the light: behind the circle, and as far off to the upper side in the open.
      shadowed: halfAt(target, sx(46), sx(32), 0),
      open: halfAt(target, sx(28), sx(63), 0),
      unshadowedBehind: halfAt(target, sx(46), sx(32), 1),
    };
    lit.stage.dispose();
    const dark = await lightSums(f, []);
    const emptyWithout = dark.out.empty;
    dark.stage.dispose();
    f.stage.dispose();
    return { ...result, emptyWithout };
  },
  async gi() {
    const direct = await shade(true, false);
    const gi = await shade(true, true);
    return { direct, gi };
  },
  async shading() {
    return shade(false, false);
  },
};

Object.assign(window, { stages: { smoke: (name: string) => smoke[name]!() }, __ready: true });
