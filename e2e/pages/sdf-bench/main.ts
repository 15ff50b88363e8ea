// Benchmark page: sets up one variant at a time and times frames in the page (e2e/bench/render.ts drives it).
import { CircleFactory, compile, CircleLight as Sdf2dCircleLight } from 'sdf-2d';
import * as THREE from 'three';
import { Circle, CircleLight, SdfRenderer, type SdfSettings } from 'three-sdf2d';
import { createNaive } from './naive.js';
import {
  type BenchScene,
  backgroundColor,
  objectColor,
  SDF2D_INTENSITY_TO_WORLD,
  type Variant,
} from './scene.js';

// sdf-2d does its lighting maths on the raw colour values; do the same so the images compare.
THREE.ColorManagement.enabled = false;

interface Active {
  canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  render(): void;
  dispose(): void;
  stats(): Record<string, number>;
}

const actives = new Map<string, Active>();
let active: Active | null = null;
const pixel = new Uint8Array(4);

function makeCanvas(scene: BenchScene): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.style.width = `${scene.width}px`;
  canvas.style.height = `${scene.height}px`;
  canvas.width = scene.width;
  canvas.height = scene.height;
  document.body.appendChild(canvas);
  return canvas;
}

function settingsParam(name: 'settings' | 'alt'): Partial<SdfSettings> {
  const given: unknown = JSON.parse(new URLSearchParams(location.search).get(name) ?? '{}');
  if (typeof given !== 'object' || given === null || Array.isArray(given))
    throw new Error(`?${name} must be a JSON object`);
  return given as Partial<SdfSettings>;
}

function tiledOverrides(variant: Variant): Partial<SdfSettings> {
  if (variant === 'tiled') return settingsParam('settings');
  if (variant === 'tiledAlt') return { ...settingsParam('settings'), ...settingsParam('alt') };
  return {};
}

async function setupThree(variant: Variant, scene: BenchScene): Promise<Active> {
  const canvas = makeCanvas(scene);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(scene.width, scene.height, false);
  renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
  const gl = renderer.getContext() as WebGL2RenderingContext;
  if (variant === 'naive') {
    const naive = createNaive(renderer, scene);
    return {
      canvas,
      gl,
      render: () => naive.render(),
      dispose: () => {
        naive.dispose();
        renderer.dispose();
      },
      stats: () => ({}),
    };
  }
  const tiled = variant === 'tiled' || variant === 'tiledAlt';
  const sdf = new SdfRenderer(renderer, {
    width: scene.width,
    height: scene.height,
    settings: {
      // (c) tiles at the library's defaults; (b) is the memoised field without tiles: one tile,
      // never split (only chunked when over-full).
      ...(tiled ? {} : { tileMultiplier: 1, maxTileSplits: 0 }),
      distanceScale: scene.distanceScale,
      lightsScale: 1,
      shadowTraceCount: scene.shadowTraceCount,
      backgroundColor: new THREE.Color(...backgroundColor(scene.coverage)),
      ...(scene.coverage ? { ambientLight: new THREE.Color(1, 1, 1), lightPenetrationRatio: 1 } : {}),
      // Experiments (render.ts --tiled-settings): ?settings={"shadowScale":0.35} overrides the tiled variant's.
      ...tiledOverrides(variant),
    },
  });
  sdf.setViewArea(new THREE.Vector2(0, 0), new THREE.Vector2(scene.width, scene.height));
  const color = new THREE.Color(...objectColor(scene.coverage));
  for (const [x, y, r] of scene.circles) sdf.add(new Circle(new THREE.Vector2(x, y), r, { color }));
  for (const [x, y, r, g, b, k] of scene.lights) {
    const light = new CircleLight(
      new THREE.Vector2(x, y),
      new THREE.Color(r, g, b),
      k * SDF2D_INTENSITY_TO_WORLD,
    );
    light.range = scene.lightRange ?? 0;
    sdf.add(light);
  }
  // Per-pass split: a 1-pixel read-back after the distance pass (only when profiling).
  const split = { distanceMs: 0, lightsMs: 0 };
  let t0 = 0;
  let t1 = 0;
  const px = new Uint8Array(4);
  if (new URLSearchParams(location.search).has('profile')) {
    sdf.addEventListener('beforerender', () => {
      t0 = performance.now();
    });
    sdf.addEventListener('afterdistance', () => {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      t1 = performance.now();
      split.distanceMs = t1 - t0;
    });
    sdf.addEventListener('render', () => {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      split.lightsMs = performance.now() - t1;
    });
  }
  await sdf.compile();
  // Let background compiles of mixed variants finish before timing.
  sdf.render();
  await sdf.compile();
  return {
    canvas,
    gl,
    render: () => sdf.render(),
    dispose: () => {
      sdf.dispose();
      renderer.dispose();
    },
    stats: () => ({ ...sdf.stats, ...split }),
  };
}

/** sdf-2d's tiling: tiles per side, and the circle counts it compiles a shader for per tile. */
export interface Sdf2dConfig {
  tileMultiplier: number;
  circleSteps: number[];
}

async function setupSdf2d(scene: BenchScene, config: Sdf2dConfig): Promise<Active> {
  const canvas = makeCanvas(scene);
  const Circle2d = CircleFactory(objectColor(scene.coverage));
  // sdf-2d silently drops circles beyond its largest step in a tile (coverage shows it).
  Circle2d.descriptor.shaderCombinationSteps = config.circleSteps;
  const renderer = await compile(canvas, [Circle2d.descriptor, Sdf2dCircleLight.descriptor], {
    shadowTraceCount: scene.shadowTraceCount,
    backgroundColor: [...backgroundColor(scene.coverage), 1],
    ...(scene.coverage ? { lightPenetrationRatio: 1 } : {}),
  });
  renderer.setRuntimeSettings({
    distanceRenderScale: scene.distanceScale,
    lightsRenderScale: 1,
    motionBlur: 0,
    tileMultiplier: config.tileMultiplier,
    enableHighDpiRendering: false,
    ...(scene.coverage ? { ambientLight: [1, 1, 1] } : {}),
  });
  renderer.setViewArea([0, scene.height], [scene.width, scene.height]);
  const circles = scene.circles.map(([x, y, r]) => new Circle2d([x, y], r));
  const lights = scene.lights.map(([x, y, r, g, b, k]) => new Sdf2dCircleLight([x, y], [r, g, b], k));
  const gl = canvas.getContext('webgl2') as WebGL2RenderingContext;
  return {
    canvas,
    gl,
    render: () => {
      for (const c of circles) renderer.addDrawable(c);
      for (const l of lights) renderer.addDrawable(l);
      renderer.renderDrawables();
    },
    dispose: () => renderer.destroy(),
    stats: () => {
      const insights = renderer.insights as unknown as Record<string, unknown> | null;
      return { programs: Number((insights?.['programCount'] as number) ?? 0) };
    },
  };
}

/**
 * Sets a variant up (replacing an earlier one of the same name) and makes it the active one.
 * `tiled:few` is a second instance of `tiled` (two scenes of one variant side by side).
 */
async function setup(variant: string, scene: BenchScene, sdf2d: Sdf2dConfig) {
  teardown(variant);
  const kind = variant.split(':')[0] as Variant;
  active = kind === 'sdf2d' ? await setupSdf2d(scene, sdf2d) : await setupThree(kind, scene);
  actives.set(variant, active);
  // sdf-2d sizes itself from a ResizeObserver; give it a frame.
  await new Promise((r) => requestAnimationFrame(() => r(null)));
  return true;
}

/** Renders `frames` frames, each synchronised by a 1-pixel read-back; returns ms per frame. */
function run(frames: number): number[] {
  if (!active) throw new Error('setup first');
  const times: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    active.render();
    active.gl.readPixels(0, 0, 1, 1, active.gl.RGBA, active.gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - start);
  }
  return times;
}

function readAll(): { width: number; height: number; data: Uint8Array } {
  if (!active) throw new Error('setup first');
  active.render();
  const { gl } = active;
  const width = gl.drawingBufferWidth;
  const height = gl.drawingBufferHeight;
  const data = new Uint8Array(width * height * 4);
  // Read the canvas, not whatever framebuffer the renderer left bound (sdf-2d leaves its own).
  const bound = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, data);
  gl.bindFramebuffer(gl.FRAMEBUFFER, bound);
  return { width, height, data };
}

/** Share of the exact object area (pixel centres inside a circle) that the image shows as object (r > b). */
function coverage(scene: BenchScene): { coverage: number; extra: number } {
  const { width, height, data } = readAll();
  const mask = new Uint8Array(width * height);
  for (const [cx, cy, r] of scene.circles) {
    for (let y = Math.max(0, Math.floor(cy - r)); y <= Math.min(height - 1, Math.ceil(cy + r)); y++) {
      for (let x = Math.max(0, Math.floor(cx - r)); x <= Math.min(width - 1, Math.ceil(cx + r)); x++) {
        if (Math.hypot(x + 0.5 - cx, y + 0.5 - cy) < r) mask[y * width + x] = 1;
      }
    }
  }
  let area = 0;
  let shown = 0;
  let extra = 0;
  for (let i = 0; i < width * height; i++) {
    const object = data[i * 4]! > data[i * 4 + 2]!;
    if (mask[i]) {
      area++;
      if (object) shown++;
    } else if (object) extra++;
  }
  return { coverage: shown / Math.max(1, area), extra: extra / Math.max(1, area) };
}

/** The current image as a PNG data URL (top row first). */
function capture(): string {
  const { width, height, data } = readAll();
  const canvas = document.createElement('canvas');
  canvas.width = width;
  canvas.height = height;
  const context = canvas.getContext('2d')!;
  const image = context.createImageData(width, height);
  for (let y = 0; y < height; y++) {
    image.data.set(data.subarray((height - 1 - y) * width * 4, (height - y) * width * 4), y * width * 4);
  }
  context.putImageData(image, 0, 0);
  return canvas.toDataURL('image/png');
}

/** Makes an already set-up variant the active one. */
function use(variant: string) {
  active = actives.get(variant) ?? null;
  if (!active) throw new Error(`${variant} not set up`);
  for (const a of actives.values()) a.canvas.style.visibility = a === active ? 'visible' : 'hidden';
}

function teardown(variant?: string) {
  for (const [v, a] of [...actives]) {
    if (variant && v !== variant) continue;
    a.dispose();
    a.canvas.remove();
    actives.delete(v);
    if (a === active) active = null;
  }
}

Object.assign(window, {
  bench: { setup, use, run, coverage, capture, teardown, stats: () => active?.stats() ?? {} },
  __ready: true,
});
