// The sdf-gi page's window API types, shared by the page (main.ts) and the tests' helper
// (support/gi.ts). Type-only: importing it pulls no page code into Node.
import type { SdfFrameStats, SdfSettings } from 'three-sdf2d';

/** Options of `giTest.render` (plain values only: they cross page.evaluate). */
export interface GiRenderOptions {
  /** SdfSettings to override (typed by key only: three's classes are too deep for page.evaluate's types). */
  settings?: Partial<Record<keyof SdfSettings, unknown>>;
  /** emissionIntensity of the scene's emitters. */
  intensity?: number;
  /** Wall thickness of the `box` scene. */
  thickness?: number;
  /** Renders before reading back (bounce light builds up over frames). */
  frames?: number;
  width?: number;
  height?: number;
  /** Read linear light from a float target instead of sRGB bytes. */
  linear?: boolean;
  withoutFloatTargets?: boolean;
  /** After `frames`, resize the output to this and render `frames` more. */
  resizeTo?: [number, number];
  /** Lose and restore the context after the first frames, then render `frames` more. */
  loseContext?: boolean;
  /** Draw through three's EffectComposer with an SdfPass (into a clone of the target). */
  composer?: boolean;
  /** On odd frames the scene's first drawable (an emitter) has its emissionIntensity × this. */
  alternate?: number;
  /** After `frames`, move the scene's first drawable by this and render `framesAfter` more. */
  moveBy?: [number, number];
  /** After `frames`, move the view by this (world units) and render `framesAfter` more. */
  panBy?: [number, number];
  /** Frames after `moveBy` / `panBy`. @defaultValue 1 */
  framesAfter?: number;
}

/** What `giTest.render` returns. */
export interface GiImage {
  width: number;
  height: number;
  /** RGBA, top row first: sRGB bytes, or linear floats with `linear`. */
  data: number[];
  stats: SdfFrameStats;
  warnings: string[];
  giAvailable: boolean;
  restores: number;
}
