// Finite-height occluder scenes of the 320×200 test world (see scenes.ts).
import * as THREE from 'three';
import {
  Circle,
  CircleLight,
  DirectionalLight,
  type Drawable,
  type Light,
  LineLight,
  type SdfSettings,
} from 'three-sdf2d';

const V = (x: number, y: number) => new THREE.Vector2(x, y);

interface Scene {
  drawables: Drawable[];
  settings?: Partial<SdfSettings>;
}

const dark: Partial<SdfSettings> = { ambientLight: new THREE.Color(0, 0, 0) };

/** A light 60 units up; an occluder (r 10 at (100, 100)) of `height` between it and the right. */
function scene(light: () => Light, height: number | null, secondShadows = true): Scene {
  const l = light();
  l.height = 60;
  const drawables: Drawable[] = [l];
  if (height !== null) drawables.push(new Circle(V(100, 100), 10, { color: 0xff0000, height }));
  return { drawables, settings: { ...dark, secondShadows } };
}

const point = () => new CircleLight(V(40, 100), 0xffffff, 150);
const line = () => new LineLight(V(40, 70), V(40, 130), 0xffffff, 60, 1);
const sun = () => {
  // Slope height / shadowDistance = 60 / 60 = 1: a 20-high occluder's shadow is 20 long.
  const s = new DirectionalLight(V(1, 0), 0xffffff, 0.6, 60);
  return s;
};

export const heightScenes: Record<string, () => Scene> = {};
for (const [name, light] of Object.entries({ point, line, sun })) {
  heightScenes[`height-${name}-low`] = () => scene(light, 20);
  heightScenes[`height-${name}-tall`] = () => scene(light, Number.POSITIVE_INFINITY);
  heightScenes[`height-${name}-alone`] = () => scene(light, null);
}
heightScenes['height-point-low-nearest'] = () => scene(point, 20, false);
// A light in the plane (height 0): even a low occluder casts an endless shadow.
heightScenes['height-point-low-ground-light'] = () => {
  const s = scene(point, 20);
  (s.drawables[0] as Light).height = 0;
  return s;
};
