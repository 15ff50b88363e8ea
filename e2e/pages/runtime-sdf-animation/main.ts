// runSdfAnimation on a real SDF scene whose cost the test changes: many lights and shapes (heavy)
// or a single light (light). The autoscaler's decisions are recorded for the test.
import * as THREE from 'three';
import {
  Circle,
  CircleLight,
  type Light,
  runSdfAnimation,
  SdfRenderer,
  type Shape,
  simulateContextLoss,
} from 'three-sdf2d';

const params = new URLSearchParams(location.search);
const width = Number(params.get('width') ?? 400);
const height = Number(params.get('height') ?? 300);
const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);
const V = (x: number, y: number) => new THREE.Vector2(x, y);

const sdf = new SdfRenderer(renderer, { settings: { tileMultiplier: 4, shadowTraceCount: 32 } });
sdf.setViewArea(V(0, 0), V(width, height));
const shapes: Shape[] = [];
const lights: Light[] = [];
let seed = 7;
const random = () => {
  seed = (seed * 16807) % 2147483647;
  return seed / 2147483647;
};
for (let i = 0; i < 40; i++) {
  shapes.push(new Circle(V(random() * width, random() * height), 4 + random() * 12, { color: 0x4069a5 }));
}
for (let i = 0; i < 12; i++) {
  lights.push(
    new CircleLight(V(random() * width, random() * height), new THREE.Color(random(), random(), 1), 60),
  );
}
sdf.add(...shapes, ...lights);

/** Heavy: every light and shape; light: one light, three shapes. */
function setLoad(heavy: boolean) {
  lights.forEach((l, i) => {
    l.visible = heavy || i === 0;
  });
  shapes.forEach((s, i) => {
    s.visible = heavy || i < 3;
  });
}
setLoad(true);

const changes: Array<{ level: number; previousLevel: number; reason: string; fps: number; t: number }> = [];
const measures: Array<{ fps: number; level: number; t: number }> = [];

async function main() {
  await sdf.compile();
  const chaos = params.has('chaos');
  if (chaos) setLoad(false);
  let frames = 0;
  const animation = runSdfAnimation(
    sdf,
    ({ time }) => {
      frames++;
      lights[0]?.center.set(width / 2 + 100 * Math.cos(time), height / 2 + 60 * Math.sin(time));
    },
    chaos
      ? { autoscale: false, motionBlur: 0.3 }
      : { autoscale: { targetFps: Number(params.get('target') ?? 10), tolerance: 3 } },
  );
  // ?chaos: random context losses under a live loop with motion blur and insights.
  const simulator = chaos
    ? simulateContextLoss(renderer, { firstAfter: 300, maxLost: 400, interval: 300 })
    : null;
  let drawnAfterRestore = 0;
  animation.context.addEventListener('restored', () => {
    const before = frames;
    requestAnimationFrame(() => requestAnimationFrame(() => (drawnAfterRestore += frames > before ? 1 : 0)));
  });
  animation.autoscaler?.addEventListener('change', (e) =>
    changes.push({
      level: e.level,
      previousLevel: e.previousLevel,
      reason: e.reason,
      fps: e.fps,
      t: performance.now(),
    }),
  );
  animation.autoscaler?.addEventListener('measure', (e) =>
    measures.push({ fps: e.fps, level: e.level, t: performance.now() }),
  );
  Object.assign(window, {
    __sdfAnimation: {
      changes,
      measures,
      setLoad,
      chaos: () => ({
        cycles: simulator?.cycles ?? 0,
        restores: animation.context.restoreCount,
        drawnAfterRestore,
        frames,
        lost: animation.context.lost,
      }),
      stopChaos: () => simulator?.stop(),
      state: () => ({
        level: animation.autoscaler?.level ?? -1,
        settings: { distanceScale: sdf.settings.distanceScale, lightsScale: sdf.settings.lightsScale },
        insights: animation.insights.get(),
      }),
    },
    __ready: true,
  });
}
void main();
