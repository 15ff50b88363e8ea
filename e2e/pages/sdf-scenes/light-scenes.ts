// Light scenes of the 320×200 test world (see scenes.ts): many lights, reach and culling.
import * as THREE from 'three';
import {
  Circle,
  CircleLight,
  DirectionalLight,
  type Drawable,
  Flashlight,
  type Light,
  LineLight,
  type SdfSettings,
  SpotLight,
} from 'three-sdf2d';

const V = (x: number, y: number) => new THREE.Vector2(x, y);

interface Scene {
  drawables: Drawable[];
  settings?: Partial<SdfSettings>;
}

function ranged<L extends Light>(light: L, range: number): L {
  light.range = range;
  return light;
}

/**
 * 4,096 ranged lights on a 64×64 lattice (circle lights and flashlights turning round), a few
 * occluders, and 20 lights the view never sees: 10 beyond the cut-off distance and 10 within it
 * whose range ends before the view.
 */
function manyLights(): Scene {
  const drawables: Drawable[] = [];
  for (let j = 0; j < 64; j++) {
    for (let i = 0; i < 64; i++) {
      const k = j * 64 + i;
      const p = V(2.5 + i * 5, 1.5 + j * 3.1);
      const color = new THREE.Color().setHSL((k * 0.137) % 1, 0.8, 0.5).multiplyScalar(0.25);
      if (k % 2 === 0) drawables.push(ranged(new CircleLight(p, color, 3), 14));
      else {
        const a = k * 0.7;
        drawables.push(ranged(new Flashlight(p, color, 6, V(Math.cos(a), Math.sin(a))), 24));
      }
    }
  }
  for (let i = 0; i < 10; i++) {
    drawables.push(ranged(new CircleLight(V(-600, 20 * i), 0xffffff, 50), 30));
    drawables.push(ranged(new CircleLight(V(-40, 20 * i), 0xffffff, 50), 30));
  }
  for (const [x, y, r] of [
    [60, 60, 14],
    [160, 120, 20],
    [260, 70, 12],
    [220, 160, 9],
  ] as const)
    drawables.push(new Circle(V(x, y), r, { color: 0xdddddd }));
  // A quarter-resolution light pass keeps the all-lights-everywhere reference affordable on SwiftShader.
  return { drawables, settings: { ambientLight: new THREE.Color(0.02, 0.02, 0.02), shadowScale: 0.25 } };
}

export const lightScenes: Record<string, () => Scene> = {
  manyLights,
};

lightScenes['rangedLight'] = () => ({
  drawables: [ranged(new CircleLight(V(100, 100), 0xffffff, 200), 80)],
  settings: { ambientLight: new THREE.Color(0, 0, 0), backgroundColor: new THREE.Color(1, 1, 1) },
});

const dark = { ambientLight: new THREE.Color(0, 0, 0) };
const occluder = (x: number, y: number, r: number) => new Circle(V(x, y), r, { color: 0xff0000 });

/** A spot light at (40, 100) pointing +x (22.5° half angle) and a circle (r 15) at (160, 100). */
function spot(castShadows: boolean, withOccluder = true): Scene {
  const light = new SpotLight(V(40, 100), 0xffffff, 200, V(1, 0), Math.PI / 8, 0.3);
  light.castShadows = castShadows;
  return { drawables: [light, ...(withOccluder ? [occluder(160, 100, 15)] : [])], settings: dark };
}

Object.assign(lightScenes, {
  spotLight: () => spot(true),
  spotLightUnshadowed: () => spot(false),
  spotLightAlone: () => spot(true, false),
  // Light travelling +x, shadows traced 60 units back: the circle (r 20 at x 100) shadows 120–160 only.
  directionalLight: () => ({
    drawables: [new DirectionalLight(V(1, 0), 0xffffff, 0.8, 60), occluder(100, 100, 20)],
    settings: dark,
  }),
  // A neon tube along y = 40 from x 60 to 260, a circle above its middle.
  lineLight: () => ({
    drawables: [new LineLight(V(60, 40), V(260, 40), 0x66ccff, 30, 2), occluder(160, 80, 12)],
    settings: dark,
  }),
  lineLightAlone: () => ({
    drawables: [new LineLight(V(60, 40), V(260, 40), 0x66ccff, 30, 2)],
    settings: dark,
  }),
} satisfies Record<string, () => Scene>);

// A white circle with no lights: only the ambient (flat, or sky blue above / ground red below).
const hemisphere = (on: boolean): Scene => ({
  drawables: [new Circle(V(160, 100), 60, { color: 0xffffff })],
  settings: {
    ambientLight: new THREE.Color(0.3, 0.3, 0.3),
    lightPenetrationRatio: 1,
    hemisphereLight: on ? { sky: new THREE.Color(0, 0, 1), ground: new THREE.Color(1, 0, 0) } : null,
  },
});
lightScenes['hemisphere'] = () => hemisphere(true);
lightScenes['flatAmbient'] = () => hemisphere(false);
