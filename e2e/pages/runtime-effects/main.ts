// Insights of a running SDF scene, and motion blur of a circle that jumps, before and after a resize.
import * as THREE from 'three';
import { EffectComposer } from 'three/addons/postprocessing/EffectComposer.js';
import { OutputPass } from 'three/addons/postprocessing/OutputPass.js';
import {
  Circle,
  CircleLight,
  MotionBlur,
  MotionBlurPass,
  RendererInsights,
  runAnimation,
  SdfPass,
  SdfRenderer,
} from 'three-sdf2d';

let width = 240;
let height = 160;
const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);
const gl = renderer.getContext();
const V = (x: number, y: number) => new THREE.Vector2(x, y);

const sdf = new SdfRenderer(renderer, {
  settings: { tileMultiplier: 4, distanceScale: 0.5, lightsScale: 1, ambientLight: new THREE.Color(1, 1, 1) },
});
sdf.setViewArea(V(0, 0), V(width, height));
const mover = new Circle(V(60, 80), 30, { color: 0xff0000 });
sdf.add(
  mover,
  new Circle(V(200, 130), 10, { color: 0x0000ff }),
  new CircleLight(V(120, 150), new THREE.Color(1, 1, 1), 100),
);
const insights = new RendererInsights(sdf);
const blur = new MotionBlur(renderer, { amount: 0.5 });

/** Canvas pixel at world (= CSS, y-up) position, read right after drawing. */
function pixel(x: number, y: number): number[] {
  const out = new Uint8Array(4);
  gl.readPixels(Math.round(x), Math.round(y), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return [...out];
}

function resize(w: number, h: number) {
  width = w;
  height = h;
  renderer.setSize(w, h);
  sdf.setSize(w, h);
  // World units stay CSS pixels: the same objects, more room.
  sdf.setViewArea(V(0, 0), V(w, h));
}

/** Draws one frame (blurred, or sharp with amount 0) with the mover at `x`; returns probe pixels. */
function frame(x: number, amount: number, probes: Array<[number, number]>): number[][] {
  mover.center.x = x;
  blur.amount = amount;
  blur.render((target) => sdf.render(target));
  return probes.map(([px, py]) => pixel(px, py));
}

async function main() {
  await sdf.compile();
  let frames = 0;
  const loop = runAnimation(() => {
    sdf.render();
    return ++frames < 40;
  });
  await loop.finished;
  const running = insights.get();

  const probes: Array<[number, number]> = [
    [60, 80],
    [180, 80],
  ];
  // Sharp references of both states.
  blur.reset();
  const sharpA = frame(60, 0, probes);
  blur.reset();
  const sharpB = frame(180, 0, probes);
  // Blurred: A, then B → B is blended over A.
  blur.reset();
  frame(60, 0.5, probes);
  const blended = frame(180, 0.5, probes);
  // Resize, keep the mover at B: the trail of A must still be there, resampled.
  resize(300, 200);
  const afterResize = frame(180, 0.5, probes);
  for (let i = 0; i < 12; i++) frame(180, 0.5, probes);
  const settled = frame(180, 0.5, probes);
  blur.reset();
  const sharpAfterResize = frame(180, 0, probes);

  // The same through EffectComposer: SdfPass → MotionBlurPass → OutputPass.
  const composer = new EffectComposer(renderer);
  composer.addPass(new SdfPass(sdf));
  const blurPass = new MotionBlurPass(renderer, { amount: 0 });
  composer.addPass(blurPass);
  composer.addPass(new OutputPass());
  const composed = (x: number, amount: number) => {
    mover.center.x = x;
    blurPass.amount = amount;
    composer.render();
    return probes.map(([px, py]) => pixel(px, py));
  };
  const composerSharpA = composed(60, 0);
  const composerSharpB = composed(180, 0);
  composed(60, 0);
  const composerBlended = composed(180, 0.5);
  composer.dispose();
  blurPass.dispose();

  // Insights disappear during a context loss and come back after it.
  const ext = gl.getExtension('WEBGL_lose_context');
  const lostEvent = new Promise((r) =>
    renderer.domElement.addEventListener('webglcontextlost', r, { once: true }),
  );
  ext?.loseContext();
  await lostEvent;
  const duringLoss = insights.get();
  // Restoring is allowed only once the lost event has been fully dispatched.
  await new Promise((r) => setTimeout(r, 20));
  const restoredEvent = new Promise((r) =>
    renderer.domElement.addEventListener('webglcontextrestored', r, { once: true }),
  );
  ext?.restoreContext();
  await restoredEvent;
  sdf.rebuild();
  await sdf.compile();
  for (let i = 0; i < 5; i++) sdf.render();
  const afterRestore = insights.get();

  Object.assign(window, {
    __effects: {
      running,
      duringLoss,
      afterRestore,
      blur: { sharpA, sharpB, blended, afterResize, settled, sharpAfterResize },
      composer: { sharpA: composerSharpA, sharpB: composerSharpB, blended: composerBlended },
    },
    __ready: true,
  });
}
void main();
