// Renders named scenes with three-sdf2d and reads them back; tests drive it via window.sdfTest.
import * as THREE from 'three';
import { circleLightDescriptor, flashlightDescriptor, SdfRenderer, type SdfSettings } from 'three-sdf2d';
import { discLightDescriptor, scenes } from './scenes.js';

const width = 320;
const height = 200;
const renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(width, height);
document.body.appendChild(renderer.domElement);
const target = new THREE.WebGLRenderTarget(width, height, { colorSpace: THREE.SRGBColorSpace });

interface RenderOptions {
  settings?: Partial<SdfSettings>;
  /** World offset added to every position and the view (precision test). */
  offset?: number;
  /** Shown on the canvas too. */
  show?: boolean;
  /** Extra renders before reading (palette-change test changes the palette in between). */
  paletteAfter?: [number, number, number][];
}

function withOffset(v: THREE.Vector2, offset: number) {
  v.x += offset;
  v.y += offset;
}

async function render(name: string, options: RenderOptions = {}) {
  const make = scenes[name];
  if (!make) throw new Error(`unknown scene ${name}`);
  const scene = make();
  const sdf = new SdfRenderer(renderer, {
    settings: { ...scene.settings, ...options.settings },
    lights: [circleLightDescriptor, flashlightDescriptor, discLightDescriptor],
  });
  const offset = options.offset ?? 0;
  for (const d of scene.drawables) {
    for (const value of Object.values(d)) {
      if (value instanceof THREE.Vector2 && value !== (d as { direction?: unknown }).direction)
        withOffset(value, offset);
      if (Array.isArray(value)) for (const v of value) if (v instanceof THREE.Vector2) withOffset(v, offset);
    }
  }
  sdf.setViewArea(new THREE.Vector2(offset, offset), new THREE.Vector2(width, height));
  sdf.add(...scene.drawables);
  await sdf.compile();
  sdf.render(target);
  if (options.paletteAfter) {
    sdf.settings.palette = options.paletteAfter.map(([r, g, b]) => new THREE.Color(r, g, b));
    sdf.render(target);
  }
  const data = new Uint8Array(width * height * 4);
  renderer.readRenderTargetPixels(target, 0, 0, width, height, data);
  if (options.show) sdf.render(null);
  const stats = { ...sdf.stats };
  sdf.dispose();
  // Flip to top-row-first like screenshots.
  const rows: number[] = [];
  for (let y = height - 1; y >= 0; y--)
    for (let x = 0; x < width * 4; x++) rows.push(data[y * width * 4 + x]!);
  return { width, height, data: rows, stats };
}

function memory() {
  return { ...renderer.info.memory, programs: renderer.info.programs?.length ?? 0 };
}

Object.assign(window, { sdfTest: { render, memory, scenes: Object.keys(scenes) }, __ready: true });
