import type { Locator, Page } from '@playwright/test';
import { PNG } from 'pngjs';

/** RGBA pixels of an element as the compositor shows it (works whatever preserveDrawingBuffer is). */
export interface Pixels {
  readonly width: number;
  readonly height: number;
  /** Row-major RGBA bytes, top row first. */
  readonly data: Uint8Array;
}

export type Rgba = [r: number, g: number, b: number, a: number];

function isPage(target: Page | Locator): target is Page {
  return typeof (target as Page).goto === 'function';
}

/** Screenshots `selector` (a canvas, usually) and decodes it into RGBA bytes. */
export async function readPixels(page: Page | Locator, selector = 'canvas'): Promise<Pixels> {
  const locator = isPage(page) ? page.locator(selector) : page;
  const png = PNG.sync.read(await locator.first().screenshot({ animations: 'disabled' }));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** The pixel at (x, y) in element pixels, origin top-left. Fractions in [0, 1) are scaled to the size. */
export function pixelAt(pixels: Pixels, x: number, y: number): Rgba {
  const px = Math.min(pixels.width - 1, Math.floor(x < 1 && x > 0 ? x * pixels.width : x));
  const py = Math.min(pixels.height - 1, Math.floor(y < 1 && y > 0 ? y * pixels.height : y));
  const i = (py * pixels.width + px) * 4;
  return [pixels.data[i]!, pixels.data[i + 1]!, pixels.data[i + 2]!, pixels.data[i + 3]!];
}

/** Largest per-channel difference between two colours (alpha ignored). */
export function colorDistance(a: Rgba | readonly number[], b: Rgba | readonly number[]): number {
  return Math.max(Math.abs(a[0]! - b[0]!), Math.abs(a[1]! - b[1]!), Math.abs(a[2]! - b[2]!));
}

/** Share of pixels whose colour is within `tolerance` of `color` (per channel, 0–255). */
export function fractionNear(pixels: Pixels, color: readonly number[], tolerance = 16): number {
  let near = 0;
  const total = pixels.width * pixels.height;
  for (let i = 0; i < total * 4; i += 4) {
    const d = Math.max(
      Math.abs(pixels.data[i]! - color[0]!),
      Math.abs(pixels.data[i + 1]! - color[1]!),
      Math.abs(pixels.data[i + 2]! - color[2]!),
    );
    if (d <= tolerance) near++;
  }
  return near / total;
}

/** Mean absolute per-channel difference (0–255) between two equally sized images. */
export function meanDifference(a: Pixels, b: Pixels): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error('meanDifference: sizes differ');
  let sum = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    sum += Math.abs(a.data[i]! - b.data[i]!) + Math.abs(a.data[i + 1]! - b.data[i + 1]!);
    sum += Math.abs(a.data[i + 2]! - b.data[i + 2]!);
  }
  return sum / ((a.data.length / 4) * 3);
}

/** Number of distinct colours (quantised to `step`), a quick "is this canvas blank?" measure. */
export function distinctColors(pixels: Pixels, step = 8): number {
  const seen = new Set<number>();
  for (let i = 0; i < pixels.data.length; i += 4) {
    const q = (c: number) => Math.floor(pixels.data[i + c]! / step);
    seen.add((q(0) << 16) | (q(1) << 8) | q(2));
  }
  return seen.size;
}

/**
 * Mean brightness gain ((r + g + b) / 3, negative changes count as 0) from `before` to `after`
 * inside the disc of radius `r` around (x, y), element pixels: how much a light added there.
 */
export function brightnessGain(before: Pixels, after: Pixels, x: number, y: number, r: number): number {
  let sum = 0;
  let n = 0;
  const y0 = Math.max(0, Math.floor(y - r));
  const y1 = Math.min(before.height - 1, Math.ceil(y + r));
  const x0 = Math.max(0, Math.floor(x - r));
  const x1 = Math.min(before.width - 1, Math.ceil(x + r));
  for (let py = y0; py <= y1; py++) {
    for (let px = x0; px <= x1; px++) {
      if ((px + 0.5 - x) ** 2 + (py + 0.5 - y) ** 2 > r * r) continue;
      const i = (py * before.width + px) * 4;
      const lum = (p: Pixels) => (p.data[i]! + p.data[i + 1]! + p.data[i + 2]!) / 3;
      sum += Math.max(0, lum(after) - lum(before));
      n++;
    }
  }
  return n > 0 ? sum / n : 0;
}
