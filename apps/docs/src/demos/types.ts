import type { SdfFrameStats } from 'three-sdf2d';

/** What the demo page hands to a demo: a box to draw in and a way to say "a frame is on screen". */
export interface DemoHost {
  /** Element to append the canvas to; the page sizes it to `width × height` CSS pixels. */
  readonly container: HTMLElement;
  readonly width: number;
  readonly height: number;
  /**
   * Call after each rendered frame with the renderer's stats: shown under the canvas, and the page
   * reports ready once frames arrive with no shader variant still compiling.
   */
  drawn(stats: Readonly<SdfFrameStats>): void;
}

/** A demo module's default export: starts drawing and returns a function that stops and cleans up. */
export type StartDemo = (host: DemoHost) => () => void;
