import type { Page, TestInfo } from '@playwright/test';
import type { GiImage, GiRenderOptions } from '../pages/sdf-gi/api.js';
import { scenePng } from './sdf-scenes.js';

export type { GiImage };
/** Options of {@link renderGi}: the page's own type. */
export type GiOptions = GiRenderOptions;

/** Renders a named scene of e2e/pages/sdf-gi (settings may hold plain values only). */
export function renderGi(page: Page, name: string, options: GiOptions = {}): Promise<GiImage> {
  return page.evaluate(
    ([n, o]) =>
      (window as unknown as { giTest: { render(n: string, o: GiOptions): Promise<GiImage> } }).giTest.render(
        n,
        o,
      ),
    [name, options] as const,
  );
}

/** Pixel at world point (x, y) of the 160×100 GI world (y-up), scaled to the image size. */
function index(image: GiImage, x: number, y: number): number {
  const px = Math.min(image.width - 1, Math.floor((x / 160) * image.width));
  const py = Math.min(image.height - 1, Math.floor(((100 - y) / 100) * image.height));
  return (py * image.width + px) * 4;
}

export function rgbAt(image: GiImage, x: number, y: number): [number, number, number] {
  const i = index(image, x, y);
  return [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
}

/** Linear RGB at a world point of a `linear` image. */
export const linearAt = rgbAt;

/** Mean absolute channel difference of two images of the same size. */
export function meanDifference(a: GiImage, b: GiImage): number {
  let sum = 0;
  for (let i = 0; i < a.data.length; i++) if (i % 4 !== 3) sum += Math.abs(a.data[i]! - b.data[i]!);
  return sum / ((a.data.length * 3) / 4);
}

/** Attaches a 4× PNG of an sRGB image to the test (and writes it to the output folder to look at). */
export async function saveGi(info: TestInfo, name: string, image: GiImage, scale = 4): Promise<void> {
  const body = scenePng(image, scale);
  await info.attach(name, { body, contentType: 'image/png' });
  const { writeFile, mkdir } = await import('node:fs/promises');
  await mkdir(info.outputDir, { recursive: true });
  await writeFile(info.outputPath(`${name}.png`), body);
}
