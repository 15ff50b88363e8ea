// GI benchmark page (e2e/bench/gi.ts drives it): one SdfRenderer per case on its own canvas,
// frames synchronised by a 1-pixel read-back, per-cascade times from a read-back after each cascade.
import * as THREE from 'three';
import { Circle, CircleLight, RendererInsights, SdfRenderer, type SdfSettings } from 'three-sdf2d';

/** A case sent from Node as plain numbers. */
export interface GiBenchCase {
  width: number;
  height: number;
  /** x, y, radius (world = output pixels, y-up). */
  circles: [number, number, number][];
  /** Indices into `circles` that emit, and their radiance. */
  emitters: number[];
  emission: number;
  /** x, y, r, g, b, intensity (world units), range. */
  lights: [number, number, number, number, number, number, number][];
  settings: Partial<SdfSettings>;
}

interface Active {
  canvas: HTMLCanvasElement;
  gl: WebGL2RenderingContext;
  sdf: SdfRenderer;
  renderer: THREE.WebGLRenderer;
  insights: RendererInsights;
  /** ms per cascade of the last profiled frame (index = cascade), or empty. */
  cascadeMs: number[];
  profile: boolean;
}

const actives = new Map<string, Active>();
const pixel = new Uint8Array(4);
const texel = new Float32Array(4);
const hues = [
  [1, 0.55, 0.25],
  [0.3, 0.6, 1],
  [1, 0.3, 0.8],
  [0.4, 1, 0.5],
];

async function setup(key: string, c: GiBenchCase): Promise<boolean> {
  teardown(key);
  const canvas = document.createElement('canvas');
  canvas.width = c.width;
  canvas.height = c.height;
  document.body.appendChild(canvas);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(c.width, c.height, false);
  const gl = renderer.getContext() as WebGL2RenderingContext;
  const sdf = new SdfRenderer(renderer, { width: c.width, height: c.height, settings: c.settings });
  sdf.setViewArea(new THREE.Vector2(0, 0), new THREE.Vector2(c.width, c.height));
  const emitting = new Set(c.emitters);
  c.circles.forEach(([x, y, r], i) => {
    const h = hues[i % hues.length]!;
    const emission = emitting.has(i) ? new THREE.Color(h[0]!, h[1]!, h[2]!) : new THREE.Color(0, 0, 0);
    sdf.add(
      new Circle(new THREE.Vector2(x, y), r, { color: 0xd9b3a6, emission, emissionIntensity: c.emission }),
    );
  });
  for (const [x, y, r, g, b, k, range] of c.lights) {
    const light = new CircleLight(new THREE.Vector2(x, y), new THREE.Color(r, g, b), k);
    light.range = range ?? 0;
    sdf.add(light);
  }
  const insights = new RendererInsights(sdf);
  const active: Active = { canvas, gl, sdf, renderer, insights, cascadeMs: [], profile: false };
  let t = 0;
  sdf.addEventListener('gicascade', (e) => {
    if (!active.profile) return;
    // A read-back of the bound (half-float) target waits for the GPU: the time since the last
    // one is this cascade's.
    if (e.phase === 'end') gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, texel);
    else gl.finish();
    const now = performance.now();
    if (e.phase === 'end') active.cascadeMs[e.cascade] = now - t;
    t = now;
  });
  await sdf.compile();
  sdf.render();
  await sdf.compile();
  actives.set(key, active);
  return true;
}

function get(key: string): Active {
  const a = actives.get(key);
  if (!a) throw new Error(`${key} not set up`);
  return a;
}

/** Renders `frames` frames of case `key`; returns ms per frame. */
function run(key: string, frames: number): number[] {
  const a = get(key);
  a.profile = false;
  const times: number[] = [];
  for (let i = 0; i < frames; i++) {
    const start = performance.now();
    a.sdf.render();
    a.gl.readPixels(0, 0, 1, 1, a.gl.RGBA, a.gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - start);
  }
  return times;
}

/**
 * Per-cascade times (index = cascade): from read-backs around each cascade of one frame, and
 * from RendererInsights' GPU timer queries after a few more frames (null where unavailable).
 */
function profile(key: string): {
  readBackMs: number[];
  gpuMs: (number | null)[];
  shadingGpuMs: number | null;
  distanceGpuMs: number | null;
  lightsGpuMs: number | null;
} {
  const a = get(key);
  a.profile = true;
  a.cascadeMs = [];
  a.sdf.render();
  a.gl.readPixels(0, 0, 1, 1, a.gl.RGBA, a.gl.UNSIGNED_BYTE, pixel);
  a.profile = false;
  const readBackMs = [...a.cascadeMs];
  for (let i = 0; i < 4; i++) run(key, 1);
  const insights = a.insights.get();
  const gi = insights?.gi;
  return {
    readBackMs,
    gpuMs: [...(gi?.cascadeGpuMs ?? [])],
    shadingGpuMs: gi?.shadingGpuMs ?? null,
    distanceGpuMs: insights?.distance.gpuMs ?? null,
    lightsGpuMs: insights?.lights.gpuMs ?? null,
  };
}

function info(key: string) {
  const a = get(key);
  const gl = a.gl;
  return {
    stats: { ...a.sdf.stats },
    timerQueries: gl.getExtension('EXT_disjoint_timer_query_webgl2') !== null,
  };
}

/** The canvas as a PNG data URL. */
function capture(key: string): string {
  const a = get(key);
  a.sdf.render();
  return a.canvas.toDataURL('image/png');
}

function teardown(key?: string) {
  for (const [k, a] of [...actives]) {
    if (key && k !== key) continue;
    a.insights.dispose();
    a.sdf.dispose();
    a.renderer.dispose();
    a.canvas.remove();
    actives.delete(k);
  }
}

Object.assign(window, { giBench: { setup, run, profile, info, capture, teardown }, __ready: true });
