// An SDF scene with a GPU noise texture, a palette and non-default settings; the test loses and
// restores the WebGL context many times and compares the pixels after each restore with before.
import * as THREE from 'three';
import {
  Circle,
  CircleLight,
  ContextLossHandler,
  createNoiseTexture,
  Flashlight,
  NoisyPolygon,
  RotatedRectangle,
  runAnimation,
  SdfRenderer,
} from 'three-sdf2d';

const width = 240;
const height = 160;
const renderer = new THREE.WebGLRenderer({ antialias: false });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);
const V = (x: number, y: number) => new THREE.Vector2(x, y);

const noise = createNoiseTexture(renderer, { size: 128, scale: 15, amplitude: 1 });
const sdf = new SdfRenderer(renderer, {
  settings: {
    tileMultiplier: 4,
    distanceScale: 0.5,
    lightsScale: 0.75,
    ambientLight: new THREE.Color(0.3, 0.2, 0.3),
    backgroundColor: new THREE.Color(0.9, 0.95, 1),
    palette: [new THREE.Color(0.2, 0.8, 0.3)],
    textures: { noiseTexture: noise.texture },
  },
});
sdf.setViewArea(V(0, 0), V(width, height));
const hexagonish = [V(150, 40), V(200, 60), V(205, 110), V(160, 130), V(120, 95)];
sdf.add(
  new Circle(V(60, 80), 30, { color: 0xd15652 }),
  new Circle(V(110, 40), 14, { paletteIndex: 0 }),
  new RotatedRectangle(V(80, 135), V(70, 12), 0.3, { color: 0x4069a5 }),
  new NoisyPolygon(hexagonish, { color: 0x52a540, noiseAmplitude: 8, noiseScale: 80 }),
  new CircleLight(V(20, 150), new THREE.Color(1, 0.8, 0.6), 120),
  new Flashlight(V(230, 10), new THREE.Color(0.6, 0.7, 1), 150, V(-1, 1).normalize()),
);
const context = new ContextLossHandler(renderer);
// ?handler=off leaves recovery to three.js alone (to see what the handler adds).
if (new URLSearchParams(location.search).get('handler') !== 'off') context.add(sdf);
const gl = renderer.getContext();

/** Renders and reads the canvas back in the same task (the drawing buffer is still intact). */
function snapshot(): Uint8Array {
  sdf.render();
  const data = new Uint8Array(width * height * 4);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
  return data;
}

function meanDifference(a: Uint8Array, b: Uint8Array): number {
  let sum = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) sum += Math.abs((a[i] ?? 0) - (b[i] ?? 0));
  return sum / ((a.length / 4) * 3);
}

const wait = (ms: number) => new Promise((r) => setTimeout(r, ms));
let framesDuringLoss = 0;
let framesDrawn = 0;

async function main() {
  await sdf.compile();
  const reference = snapshot();
  // The application keeps animating through every loss; the guard pauses the drawing.
  runAnimation(() => {
    if (context.lost) framesDuringLoss++;
    if (context.guard(() => sdf.render()) !== undefined || !context.lost) framesDrawn++;
  });
  const settingsBefore = { ...sdf.settings };
  const ext = gl.getExtension('WEBGL_lose_context');
  if (!ext) throw new Error('WEBGL_lose_context missing');

  async function cycle(i: number): Promise<number> {
    const lost = new Promise((r) => context.addEventListener('lost', r));
    ext?.loseContext();
    await lost;
    // Calls while lost must not throw: a render, a settings change, a compile.
    context.guard(() => sdf.render());
    sdf.render();
    void sdf.compile().catch(() => undefined);
    await wait((i * 37) % 120); // vary how long the context stays lost
    const restored = new Promise<Promise<void>>((r) =>
      context.addEventListener('restored', (e) => r(e.compiled)),
    );
    ext?.restoreContext();
    await await restored;
    await wait(0);
    return meanDifference(reference, snapshot());
  }

  Object.assign(window, {
    __context: {
      run: async (cycles: number) => {
        const differences: number[] = [];
        for (let i = 0; i < cycles; i++) differences.push(await cycle(i));
        return {
          differences,
          referenceColors: new Set(
            Array.from(
              { length: width * height },
              (_, k) =>
                (reference[k * 4]! >> 3) * 1024 +
                (reference[k * 4 + 1]! >> 3) * 32 +
                (reference[k * 4 + 2]! >> 3),
            ),
          ).size,
          restoreCount: context.restoreCount,
          // The same values and the same Color / Texture objects as before the first loss.
          settingsKept: Object.entries(settingsBefore).every(
            ([key, value]) => sdf.settings[key as keyof typeof settingsBefore] === value,
          ),
          framesDuringLoss,
          framesDrawn,
          programs: renderer.info.programs?.length ?? 0,
          textures: renderer.info.memory.textures,
        };
      },
      baseline: () => ({
        programs: renderer.info.programs?.length ?? 0,
        textures: renderer.info.memory.textures,
      }),
    },
    __ready: true,
  });
}
void main();
