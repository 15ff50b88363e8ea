// Renders the GI scenes with three-sdf2d and reads them back; tests drive it via window.giTest.
import * as THREE from 'three';
import { EffectComposer } from 'three/examples/jsm/postprocessing/EffectComposer.js';
import { ContextLossHandler, SdfPass, SdfRenderer, type SdfSettings } from 'three-sdf2d';
import type { GiImage, GiRenderOptions } from './api.js';
import { scenes } from './scenes.js';

const WORLD = new THREE.Vector2(160, 100);

function makeRenderer(withoutFloatTargets: boolean): THREE.WebGLRenderer {
  const canvas = document.createElement('canvas');
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2');
  if (withoutFloatTargets) {
    // WebGL2 enables float render targets only through getExtension: hiding it really disables them.
    const original = gl.getExtension.bind(gl);
    gl.getExtension = ((name: string) =>
      name === 'EXT_color_buffer_float' ? null : original(name)) as typeof gl.getExtension;
  }
  const r = new THREE.WebGLRenderer({ canvas, context: gl, antialias: false });
  r.setPixelRatio(1);
  document.body.appendChild(canvas);
  return r;
}

const renderers = new Map<boolean, THREE.WebGLRenderer>();
const rendererFor = (noFloat: boolean) => {
  let r = renderers.get(noFloat);
  if (!r) {
    r = makeRenderer(noFloat);
    renderers.set(noFloat, r);
  }
  return r;
};

function read(r: THREE.WebGLRenderer, target: THREE.WebGLRenderTarget, linear: boolean): number[] {
  const { width, height } = target;
  const data = linear ? new Float32Array(width * height * 4) : new Uint8Array(width * height * 4);
  r.readRenderTargetPixels(target, 0, 0, width, height, data);
  const rows: number[] = [];
  for (let y = height - 1; y >= 0; y--)
    for (let x = 0; x < width * 4; x++) rows.push(data[y * width * 4 + x]!);
  return rows;
}

async function render(name: string, o: GiRenderOptions = {}): Promise<GiImage> {
  const make = scenes[name];
  if (!make) throw new Error(`unknown scene ${name}`);
  const scene = make(o);
  const warnings: string[] = [];
  const warn = console.warn;
  console.warn = (...args: unknown[]) => {
    warnings.push(args.map(String).join(' '));
    warn(...args);
  };
  const r = rendererFor(o.withoutFloatTargets ?? false);
  let width = o.width ?? WORLD.x;
  let height = o.height ?? WORLD.y;
  r.setSize(width, height, false);
  const makeTarget = () =>
    new THREE.WebGLRenderTarget(
      width,
      height,
      o.linear ? { type: THREE.FloatType } : { colorSpace: THREE.SRGBColorSpace },
    );
  let target = makeTarget();
  const sdf = new SdfRenderer(r, {
    width,
    height,
    settings: {
      ambientLight: new THREE.Color(0, 0, 0),
      backgroundColor: new THREE.Color(1, 1, 1),
      lightPenetrationRatio: 1,
      dithering: false,
      globalIllumination: true,
      giBounce: 0,
      // Small canvases: probes every 2 px keep the test scenes' walls and shadows resolved.
      giProbeSpacing: 2,
      ...scene.settings,
      ...(o.settings as Partial<SdfSettings>),
    },
  });
  const context = new ContextLossHandler(r).add(sdf);
  sdf.setViewArea(new THREE.Vector2(0, 0), WORLD);
  sdf.add(...scene.drawables);
  await sdf.compile();
  const frames = Math.max(1, o.frames ?? 1);
  // Through EffectComposer the SdfPass draws into the composer's own clone of the target.
  const composer = o.composer ? new EffectComposer(r, target.clone()) : null;
  if (composer) {
    composer.renderToScreen = false;
    composer.addPass(new SdfPass(sdf));
  }
  // The first drawable is the scene's emitter (alternate, moveBy).
  const first = scene.drawables[0] as unknown as { center: THREE.Vector2; emissionIntensity: number };
  const intensity = first.emissionIntensity;
  let frame = 0;
  const run = (count = frames) => {
    for (let i = 0; i < count; i++, frame++) {
      if (o.alternate !== undefined) first.emissionIntensity = intensity * (frame % 2 ? o.alternate : 1);
      context.guard(() => (composer ? composer.render() : sdf.render(target)));
    }
  };
  run();
  if (o.moveBy) {
    first.center.add(new THREE.Vector2(...o.moveBy));
    run(o.framesAfter ?? 1);
  }
  if (o.panBy) {
    sdf.setViewArea(new THREE.Vector2(...o.panBy), WORLD);
    run(o.framesAfter ?? 1);
  }
  if (o.resizeTo) {
    [width, height] = o.resizeTo;
    target.dispose();
    target = makeTarget();
    r.setSize(width, height, false);
    sdf.setSize(width, height);
    run();
  }
  if (o.loseContext) {
    const ext = r.getContext().getExtension('WEBGL_lose_context');
    if (!ext) throw new Error('no WEBGL_lose_context');
    const restored = new Promise<Promise<void>>((resolve) =>
      context.addEventListener('restored', (e) => resolve(e.compiled)),
    );
    const lost = new Promise((resolve) => context.addEventListener('lost', resolve));
    ext.loseContext();
    await lost;
    // Restoring is refused until the lost event's task is over.
    await new Promise((resolve) => setTimeout(resolve, 10));
    context.guard(() => sdf.render(target));
    ext.restoreContext();
    await await restored;
    target.dispose();
    target = makeTarget();
    run();
  }
  const data = read(r, composer ? composer.readBuffer : target, o.linear ?? false);
  const image = {
    width,
    height,
    data,
    stats: { ...sdf.stats },
    warnings,
    giAvailable: sdf.giAvailable,
    restores: context.restoreCount,
  };
  console.warn = warn;
  context.dispose();
  composer?.dispose();
  sdf.dispose();
  target.dispose();
  return image;
}

Object.assign(window, { giTest: { render, scenes: Object.keys(scenes) }, __ready: true });
