/** The benchmark scene, generated in Node and sent to the page as plain numbers. */
export interface BenchScene {
  width: number;
  height: number;
  /** x, y, radius in world units (world = output pixels, y-up). */
  circles: [number, number, number][];
  /** x, y, r, g, b, intensity in sdf-2d units (three-sdf2d uses intensity × 1500 world units). */
  lights: [number, number, number, number, number, number][];
  shadowTraceCount: number;
  distanceScale: number;
  /** Range of every three-sdf2d light in world units (0 or absent: automatic; sdf-2d has none). */
  lightRange?: number;
  /** Coverage mode: pure red objects on a pure blue background. */
  coverage: boolean;
}

/** `tiledAlt`: the tiled renderer with `?alt=` settings on top (before/after experiments in one run). */
export type Variant = 'naive' | 'memoised' | 'tiled' | 'tiledAlt' | 'sdf2d';

/** sdf-2d scales light intensities by this to world units (see its light serialisation). */
export const SDF2D_INTENSITY_TO_WORLD = 1500;

export const objectColor = (coverage: boolean): [number, number, number] =>
  coverage ? [1, 0, 0] : [0.85, 0.35, 0.3];
export const backgroundColor = (coverage: boolean): [number, number, number] =>
  coverage ? [0, 0, 1] : [1, 1, 1];
