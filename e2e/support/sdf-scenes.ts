import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import type { SdfFrameStats } from 'three-sdf2d';

/** What the sdf-scenes page returns for one render (RGBA, top row first). */
export interface SceneImage {
  width: number;
  height: number;
  data: number[];
  stats: SdfFrameStats & { fieldEncoding: 'float' | 'byte' };
}

export interface SceneOptions {
  settings?: Record<string, unknown>;
  offset?: number;
  show?: boolean;
  paletteAfter?: [number, number, number][];
  encoding?: 'auto' | 'float' | 'byte';
  withoutFloatTargets?: boolean;
  /** Read the frame drawn once the light program variant for the scene's light types compiled. */
  settle?: boolean;
}

/** Renders a named scene of e2e/pages/sdf-scenes in the page and returns its pixels. */
export function renderScene(page: Page, name: string, options: SceneOptions = {}): Promise<SceneImage> {
  return page.evaluate(
    ([n, o]) =>
      (
        window as unknown as { sdfTest: { render(n: string, o: SceneOptions): Promise<SceneImage> } }
      ).sdfTest.render(n, o),
    [name, options] as const,
  );
}

/** Pixel at world point (x, y) of the 320×200 test world (y-up). */
export function world(image: SceneImage, x: number, y: number): [number, number, number] {
  const px = Math.min(image.width - 1, Math.floor(x));
  const py = Math.min(image.height - 1, Math.floor(image.height - y));
  const i = (py * image.width + px) * 4;
  return [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
}

export const isRed = ([r, g, b]: number[]) => r! > 150 && g! < 90 && b! < 90;
export const brightness = ([r, g, b]: number[]) => (r! + g! + b!) / 3;

/** Largest channel difference and share of pixels differing by more than `tolerance`. */
export function compareImages(a: SceneImage, b: SceneImage, tolerance = 2): { max: number; share: number } {
  let max = 0;
  let over = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(
      Math.abs(a.data[i]! - b.data[i]!),
      Math.abs(a.data[i + 1]! - b.data[i + 1]!),
      Math.abs(a.data[i + 2]! - b.data[i + 2]!),
    );
    max = Math.max(max, d);
    if (d > tolerance) over++;
  }
  return { max, share: over / (a.data.length / 4) };
}

/** Encodes a scene image as PNG (to attach to a test and look at). */
export function scenePng(image: Pick<SceneImage, 'width' | 'height' | 'data'>, scale = 1): Buffer {
  const png = new PNG({ width: image.width * scale, height: image.height * scale });
  for (let y = 0; y < png.height; y++) {
    for (let x = 0; x < png.width; x++) {
      const from = (Math.floor(y / scale) * image.width + Math.floor(x / scale)) * 4;
      const to = (y * png.width + x) * 4;
      for (let c = 0; c < 3; c++) png.data[to + c] = image.data[from + c]!;
      png.data[to + 3] = 255;
    }
  }
  return PNG.sync.write(png);
}
