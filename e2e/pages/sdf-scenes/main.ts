// Renders named scenes with three-sdf2d and reads them back; tests drive it via window.sdfTest.
import * as THREE from 'three';
import { EffectComposer } from 'three/examples/jsm/postprocessing/EffectComposer.js';
import { OutputPass } from 'three/examples/jsm/postprocessing/OutputPass.js';
import { RenderPass } from 'three/examples/jsm/postprocessing/RenderPass.js';
import { builtinLightTypes, Circle, CircleLight, SdfPass, SdfRenderer, type SdfSettings } from 'three-sdf2d';
import { discLightDescriptor, scenes } from './scenes.js';

const width = 320;
const height = 200;
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);
const target = new THREE.WebGLRenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace });

/**
 * A second renderer whose context pretends EXT_color_buffer_float does not exist. WebGL2 enables
 * the extension only through getExtension, so float render targets really do not work on it.
 */
let noFloat: { renderer: THREE.WebGLRenderer; target: THREE.WebGLRenderTarget } | null = null;
function noFloatRenderer() {
  if (noFloat) return noFloat;
  const canvas = document.createElement('canvas');
  const gl = canvas.getContext('webgl2', { antialias: false, preserveDrawingBuffer: true });
  if (!gl) throw new Error('no WebGL2');
  const original = gl.getExtension.bind(gl);
  gl.getExtension = ((name: string) =>
    name === 'EXT_color_buffer_float' ? null : original(name)) as typeof gl.getExtension;
  const r = new THREE.WebGLRenderer({ canvas, context: gl, antialias: false });
  r.setPixelRatio(1);
  r.setSize(width, height, false);
  noFloat = {
    renderer: r,
    target: new THREE.WebGLRenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace }),
  };
  return noFloat;
}

interface RenderOptions {
  settings?: Partial<SdfSettings>;
  /** World offset added to every position and the view (precision test). */
  offset?: number;
  /** Shown on the canvas too. */
  show?: boolean;
  /** Extra renders before reading (palette-change test changes the palette in between). */
  paletteAfter?: [number, number, number][];
  /** SdfRendererOptions.fieldEncoding. */
  encoding?: 'auto' | 'float' | 'byte';
  /** Render on a context without EXT_color_buffer_float. */
  withoutFloatTargets?: boolean;
  /**
   * Read the frame after the light program variant for the scene's light types has compiled
   * (the first frame draws with the program for every type while it compiles).
   */
  settle?: boolean;
}

function withOffset(v: THREE.Vector2, offset: number) {
  v.x += offset;
  v.y += offset;
}

async function render(name: string, options: RenderOptions = {}) {
  const make = scenes[name];
  if (!make) throw new Error(`unknown scene ${name}`);
  const scene = make();
  const on = options.withoutFloatTargets ? noFloatRenderer() : { renderer, target };
  const sdf = new SdfRenderer(on.renderer, {
    settings: { ...scene.settings, ...options.settings },
    lights: [...builtinLightTypes, discLightDescriptor],
    ...(options.encoding ? { fieldEncoding: options.encoding } : {}),
  });
  const offset = options.offset ?? 0;
  // Move every 'position' property (not sizes or directions) by the offset.
  for (const d of scene.drawables) {
    const values = d as unknown as Record<string, unknown>;
    for (const [name, spec] of Object.entries(d.descriptor.properties)) {
      const isPosition = spec === 'position' || (typeof spec === 'object' && spec.kind === 'position');
      if (!isPosition) continue;
      const value = values[name];
      if (value instanceof THREE.Vector2) withOffset(value, offset);
      if (Array.isArray(value)) for (const v of value) if (v instanceof THREE.Vector2) withOffset(v, offset);
    }
  }
  sdf.setViewArea(new THREE.Vector2(offset, offset), new THREE.Vector2(width, height));
  sdf.add(...scene.drawables);
  await sdf.compile();
  sdf.render(on.target);
  if (options.settle) {
    await sdf.compile();
    sdf.render(on.target);
  }
  if (options.paletteAfter) {
    sdf.settings.palette = options.paletteAfter.map(([r, g, b]) => new THREE.Color(r, g, b));
    sdf.render(on.target);
  }
  const data = new Uint8Array(width * height * 4);
  on.renderer.readRenderTargetPixels(on.target, 0, 0, width, height, data);
  if (options.show) sdf.render(null);
  const stats = { ...sdf.stats, fieldEncoding: sdf.fieldEncoding };
  sdf.dispose();
  // Flip to top-row-first like screenshots.
  const rows: number[] = [];
  for (let y = height - 1; y >= 0; y--)
    for (let x = 0; x < width * 4; x++) rows.push(data[y * width * 4 + x]!);
  return { width, height, data: rows, stats };
}

/** Ordinary three.js content (a blue square) under an SDF circle, through EffectComposer. */
async function composer() {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0, 0, 0);
  const camera = new THREE.OrthographicCamera(0, width, height, 0, -1, 1);
  const square = new THREE.Mesh(
    new THREE.PlaneGeometry(100, 100),
    new THREE.MeshBasicMaterial({ color: 0x0000ff }),
  );
  square.position.set(60, 100, 0);
  scene.add(square);
  const sdf = new SdfRenderer(renderer, {
    settings: { backgroundOpacity: 0, ambientLight: new THREE.Color(0, 0, 0), lightPenetrationRatio: 1 },
  });
  sdf.setViewArea(new THREE.Vector2(0, 0), new THREE.Vector2(width, height));
  sdf.add(
    new Circle(new THREE.Vector2(220, 100), 40, { color: 0xff0000 }),
    new CircleLight(new THREE.Vector2(160, 100), 0xffffff, 4000),
  );
  await sdf.compile();
  const composer = new EffectComposer(renderer);
  composer.addPass(new RenderPass(scene, camera));
  const pass = new SdfPass(sdf);
  composer.addPass(pass);
  composer.addPass(new OutputPass());
  composer.render();
  const gl = renderer.getContext();
  const data = new Uint8Array(width * height * 4);
  renderer.setRenderTarget(null);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
  const at = (x: number, y: number) => [...data.slice((y * width + x) * 4, (y * width + x) * 4 + 3)];
  const result = { square: at(60, 100), circle: at(220, 100), empty: at(300, 20) };
  pass.dispose();
  composer.dispose();
  sdf.dispose();
  return result;
}

function memory() {
  return { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
}

Object.assign(window, { sdfTest: { render, memory, composer, scenes: Object.keys(scenes) }, __ready: true });
