// GI test scenes in a 160×100 world (y-up), drawn 1:1.
import { Color, Vector2 } from 'three';
import {
  Circle,
  CircleLight,
  type Drawable,
  MetaCircle,
  RotatedRectangle,
  type SdfSettings,
} from 'three-sdf2d';

export interface GiScene {
  drawables: Drawable[];
  settings?: Partial<SdfSettings>;
}

export interface SceneParameters {
  /** emissionIntensity of the scene's emitters. */
  intensity?: number;
  /** Wall thickness of the `box` scene (world units, 1 px at 160×100). */
  thickness?: number;
}

const wall = (x: number, y: number, w: number, h: number, color = 0xffffff) =>
  new RotatedRectangle(new Vector2(x, y), new Vector2(w, h), 0, { color });

export const scenes: Record<string, (p: SceneParameters) => GiScene> = {
  // A warm emitter on the left, a bar (the occluder) in the middle: its left face and the floor
  // before it are lit, the floor behind it is in shadow.
  occluder: ({ intensity = 1 }) => ({
    drawables: [
      new Circle(new Vector2(25, 50), 8, {
        color: 0xffffff,
        emission: new Color(1, 0.8, 0.5),
        emissionIntensity: intensity,
      }),
      wall(85, 50, 8, 60),
    ],
  }),
  // A closed room (walls 4 units thick, 2 field texels at distanceScale 0.5), a bright emitter outside.
  room: ({ intensity = 4 }) => ({
    drawables: [
      new Circle(new Vector2(20, 50), 8, { emission: new Color(1, 1, 1), emissionIntensity: intensity }),
      wall(100, 82, 64, 4),
      wall(100, 18, 64, 4),
      wall(70, 50, 4, 68),
      wall(130, 50, 4, 68),
    ],
  }),
  // A closed box (outer 66–134 × 14–86, walls `thickness` thick inward), a bright emitter outside.
  box: ({ intensity = 4, thickness = 8 }) => {
    const t = thickness;
    return {
      drawables: [
        new Circle(new Vector2(20, 50), 8, { emission: new Color(1, 1, 1), emissionIntensity: intensity }),
        wall(100, 86 - t / 2, 68, t),
        wall(100, 14 + t / 2, 68, t),
        wall(66 + t / 2, 50, t, 72),
        wall(134 - t / 2, 50, t, 72),
      ],
    };
  },
  // A small bright emitter alone on a plain floor (rings of the cascades show around it).
  spot: ({ intensity = 8 }) => ({
    drawables: [
      new Circle(new Vector2(80, 50), 3, { emission: new Color(1, 1, 1), emissionIntensity: intensity }),
    ],
  }),
  // The occluder scene with its emitter made of three melted MetaCircles (a smooth union).
  meta: ({ intensity = 1 }) => ({
    drawables: [
      ...[20, 25, 30].map(
        (x) =>
          new MetaCircle(new Vector2(x, 50), 5, {
            color: 0xffffff,
            emission: new Color(1, 0.8, 0.5),
            emissionIntensity: intensity,
          }),
      ),
      wall(85, 50, 8, 60),
    ],
  }),
  // Nothing emits: only darkness.
  dark: () => ({ drawables: [wall(80, 50, 40, 20), new Circle(new Vector2(30, 30), 10)] }),
  // A red emitter near a white wall (bounce light lights the floor in front of the wall).
  bounce: ({ intensity = 1 }) => ({
    drawables: [
      new Circle(new Vector2(40, 50), 6, { emission: new Color(1, 0.2, 0.1), emissionIntensity: intensity }),
      wall(110, 50, 20, 90),
      wall(40, 30, 50, 6),
    ],
  }),
  // A large solid block lit from its left, with a small sign on its top face: its inside must be
  // lit smoothly (no stripes of the nearest edge's light, no ridge along its diagonals).
  block: ({ intensity = 1 }) => ({
    drawables: [
      new Circle(new Vector2(22, 50), 6, { emission: new Color(1, 0.9, 0.7), emissionIntensity: intensity }),
      new RotatedRectangle(new Vector2(110, 77), new Vector2(8, 3), 0, {
        emission: new Color(0.2, 1, 0.4),
        emissionIntensity: 2 * intensity,
      }),
      wall(100, 45, 90, 56),
    ],
  }),
  // Direct light only (a circle light) and a GI emitter: the fallback must still show the light.
  lamp: ({ intensity = 1 }) => ({
    drawables: [
      new Circle(new Vector2(40, 50), 6, { emission: new Color(0.2, 1, 0.4), emissionIntensity: intensity }),
      wall(100, 50, 8, 50),
      new CircleLight(new Vector2(60, 70), new Color(1, 1, 1), 1500),
    ],
  }),
};
