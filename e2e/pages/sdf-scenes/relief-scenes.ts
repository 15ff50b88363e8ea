// Relief scenes of the 320×200 test world (see scenes.ts): 2.5D shading from the field.
import * as THREE from 'three';
import {
  Circle,
  CircleLight,
  DirectionalLight,
  type Drawable,
  Flashlight,
  type Light,
  LineLight,
  MetaCircle,
  type Relief,
  RotatedRectangle,
  type SdfSettings,
  SpotLight,
} from 'three-sdf2d';

const V = (x: number, y: number) => new THREE.Vector2(x, y);

interface Scene {
  drawables: Drawable[];
  settings?: Partial<SdfSettings>;
}

const look: Partial<SdfSettings> = {
  ambientLight: new THREE.Color(0.02, 0.02, 0.02),
  lightPenetrationRatio: 1,
};

/** Lights left of the shape (x ≈ 40–60, y 100), one of each type, all shining toward +x. */
const lightsFromTheLeft: Record<string, () => Light> = {
  circle: () => new CircleLight(V(40, 100), 0xffffff, 150),
  flashlight: () => new Flashlight(V(40, 100), 0xffffff, 150, V(1, 0)),
  spot: () => new SpotLight(V(40, 100), 0xffffff, 150, V(1, 0), Math.PI / 3, 0.2),
  directional: () => new DirectionalLight(V(1, 0), 0xffffff, 0.5, 40),
  line: () => new LineLight(V(50, 20), V(50, 180), 0xffffff, 60, 1),
};

/** A white disc (r 60, deeper than the field clamp of ~24) at (160, 100), lit from the left. */
function disc(relief: Relief, light: string, extra: Drawable[] = []): Scene {
  const make = lightsFromTheLeft[light];
  if (!make) throw new Error(`unknown light ${light}`);
  return {
    drawables: [new Circle(V(160, 100), 60, { color: 0xffffff, relief }), make(), ...extra],
    settings: look,
  };
}

export const reliefScenes: Record<string, () => Scene> = {};
for (const light of Object.keys(lightsFromTheLeft)) {
  reliefScenes[`dome-${light}`] = () => disc('dome', light);
  reliefScenes[`flat-${light}`] = () => disc('none', light);
}
// A flat disc beside a small domed one (far right): relief shading is on, the flat disc must not change.
reliefScenes['flat-circle-beside-dome'] = () =>
  disc('none', 'circle', [new Circle(V(290, 30), 14, { color: 0xffffff, relief: 'dome' })]);
reliefScenes['flat-circle-alone'] = () =>
  disc('none', 'circle', [new Circle(V(290, 30), 14, { color: 0xffffff })]);

// The light's height sets its elevation for N·L: high (height 1000, nearly overhead) and low (20).
for (const [name, height] of [
  ['high', 1000],
  ['low', 20],
] as const) {
  reliefScenes[`dome-circle-${name}`] = () => {
    const scene = disc('dome', 'circle');
    (scene.drawables[1] as Light).height = height;
    return scene;
  };
}

/** A box 140 × 100 at (160, 100) with a 14-unit bevel, lit from the left. */
const box = (relief: Relief): Scene => ({
  drawables: [
    new RotatedRectangle(V(160, 100), V(140, 100), 0, { color: 0xffffff, relief }),
    lightsFromTheLeft['circle']!(),
  ],
  settings: look,
});
reliefScenes['bevel'] = () => box({ kind: 'bevel', width: 14 });
reliefScenes['bevelFlat'] = () => box('none');

// Hemisphere ambient by the relief's normal: sky (blue) where it faces up, ground (red) below.
reliefScenes['dome-hemisphere'] = () => ({
  drawables: [new Circle(V(160, 100), 60, { color: 0xffffff, relief: 'dome' })],
  settings: {
    ...look,
    hemisphereLight: { sky: new THREE.Color(0, 0, 1), ground: new THREE.Color(1, 0, 0) },
  },
});

// Smooth unions blend their members' relief: two domed meta circles, lit from the left.
reliefScenes['dome-meta'] = () => ({
  drawables: [
    new MetaCircle(V(130, 100), 40, { color: 0xffffff, relief: 'dome' }),
    new MetaCircle(V(200, 100), 40, { color: 0xffffff, relief: 'dome' }),
    lightsFromTheLeft['circle']!(),
  ],
  settings: look,
});
