// Test scenes in a 320×200 world whose units are output pixels (view (0,0)–(320,200)).
import * as THREE from 'three';
import {
  Capsule,
  Circle,
  CircleLight,
  ColorfulCircle,
  type Drawable,
  Droplet,
  defineLight,
  defineShape,
  Flashlight,
  Hexagon,
  InvertedTunnel,
  Light,
  MetaCircle,
  NoisyPolygon,
  Polygon,
  RotatedRectangle,
  RoundedBox,
  type SdfSettings,
  Shape,
} from 'three-sdf2d';
import { heightScenes } from './height-scenes.js';
import { lightScenes } from './light-scenes.js';
import { metaClusterCircles } from './meta-cluster.js';
import { reliefScenes } from './relief-scenes.js';

const V = (x: number, y: number) => new THREE.Vector2(x, y);
const red = 0xff0000;

/** A user shape: a ring. */
export const ringDescriptor = defineShape<Ring>({
  name: 'ring',
  properties: { center: 'position', radius: 'float', width: 'float' },
  glsl: 'float sdf(vec2 p, vec2 c, float r, float w) { return abs(length(p - c) - r) - w; }',
  lowerBound: (s, p) => Math.abs(p.distanceTo(s.center) - s.radius) - s.width,
});
export class Ring extends Shape {
  readonly descriptor = ringDescriptor;
  constructor(
    public center: THREE.Vector2,
    public radius: number,
    public width: number,
    color: THREE.ColorRepresentation,
  ) {
    super({ color });
  }
}

/** A user light: uniform disc of light with a hard rim. */
export const discLightDescriptor = defineLight({
  name: 'discLight',
  properties: { center: 'position', color: 'color', radius: 'float' },
  glsl: 'vec3 light(vec2 p, vec2 c, vec3 color, float r) { return color * step(length(p - c), r); }',
});
export class DiscLight extends Light {
  readonly descriptor = discLightDescriptor;
  constructor(
    center: THREE.Vector2,
    color: THREE.ColorRepresentation,
    public radius: number,
  ) {
    super(center, new THREE.Color(color), 1);
  }
}

export interface Scene {
  drawables: Drawable[];
  settings?: Partial<SdfSettings>;
}

const flat = (drawables: Drawable[], settings: Partial<SdfSettings> = {}): Scene => ({
  // A strong close light and no ambient variation keep object colours easy to check.
  drawables: [...drawables, new CircleLight(V(160, 100), 0xffffff, 4000)],
  settings: { ambientLight: new THREE.Color(0, 0, 0), lightPenetrationRatio: 1, ...settings },
});

export const scenes: Record<string, () => Scene> = {
  circle: () => flat([new Circle(V(160, 100), 40, { color: red })]),
  metaCircle: () =>
    flat([new MetaCircle(V(130, 100), 30, { color: red }), new MetaCircle(V(190, 100), 30, { color: red })]),
  metaCluster: () =>
    flat(metaClusterCircles().map(([x, y, r]) => new MetaCircle(V(x, y), r, { color: red }))),
  hexagon: () => flat([new Hexagon(V(160, 100), 50, { color: red })]),
  rotatedRectangle: () => flat([new RotatedRectangle(V(160, 100), V(120, 30), Math.PI / 4, { color: red })]),
  roundedBox: () => flat([new RoundedBox(V(160, 100), V(120, 80), 20, 0, { color: red })]),
  capsule: () => flat([new Capsule(V(100, 100), V(220, 100), 20, { color: red })]),
  droplet: () => flat([new Droplet(V(100, 100), V(220, 100), 40, 10, { color: red })]),
  polygon: () => flat([new Polygon([V(100, 50), V(220, 50), V(160, 160)], { color: red })]),
  noisyPolygon: () =>
    flat([
      new NoisyPolygon([V(100, 50), V(220, 50), V(220, 150), V(100, 150)], { color: red, noiseAmplitude: 8 }),
    ]),
  invertedTunnel: () =>
    flat([new InvertedTunnel(V(60, 100), V(260, 100), 50, 50, { color: red, noiseAmplitude: 4 })]),
  colorfulCircle: () =>
    flat([new ColorfulCircle(V(100, 100), 30, 1), new ColorfulCircle(V(220, 100), 30, 2)], {
      palette: [new THREE.Color(0, 0, 0), new THREE.Color(0, 1, 0), new THREE.Color(0, 0, 1)],
    }),
  ring: () => flat([new Ring(V(160, 100), 50, 8, red)]),
  invertedWorld: () => flat([new Circle(V(160, 100), 60, { color: red })], { isWorldInverted: true }),
  circleLight: () => ({
    drawables: [new Circle(V(160, 100), 20, { color: red }), new CircleLight(V(60, 100), 0xffffff, 60)],
    settings: { ambientLight: new THREE.Color(0, 0, 0) },
  }),
  // B (r 10 at x 200) stands in the shadow of A (r 15 at x 100) of a light at x 40.
  shadowInShadow: () => ({
    drawables: [
      new Circle(V(100, 100), 15, { color: red }),
      new Circle(V(200, 100), 10, { color: red }),
      new CircleLight(V(40, 100), 0xffffff, 200),
    ],
    settings: { ambientLight: new THREE.Color(0, 0, 0) },
  }),
  shadowInShadowWithoutB: () => ({
    drawables: [new Circle(V(100, 100), 15, { color: red }), new CircleLight(V(40, 100), 0xffffff, 200)],
    settings: { ambientLight: new THREE.Color(0, 0, 0) },
  }),
  flashlight: () => ({
    drawables: [new Flashlight(V(40, 100), 0xffffff, 200, V(1, 0))],
    settings: { ambientLight: new THREE.Color(0, 0, 0) },
  }),
  discLight: () => ({
    drawables: [new DiscLight(V(160, 100), 0x00ff00, 50)],
    settings: { ambientLight: new THREE.Color(0, 0, 0) },
  }),
  gradient: () => ({
    drawables: [new CircleLight(V(-60, 100), 0xffffff, 200)],
    settings: { ambientLight: new THREE.Color(0, 0, 0) },
  }),
  manyCircles: () => {
    // 2,000 circles of radius 2 on a 50×40 grid: each must show as a red dot.
    const drawables: Drawable[] = [];
    for (let j = 0; j < 40; j++) {
      for (let i = 0; i < 50; i++) drawables.push(new Circle(V(4 + i * 6.4, 5 + j * 5), 1.6, { color: red }));
    }
    return flat(drawables);
  },
  mixed: () => {
    let seed = 7;
    const rnd = () => {
      seed = (seed * 16807) % 2147483647;
      return seed / 2147483647;
    };
    const drawables: Drawable[] = [];
    for (let i = 0; i < 60; i++) {
      const c = new THREE.Color().setHSL(rnd(), 0.7, 0.5);
      const p = V(rnd() * 320, rnd() * 200);
      if (i % 3 === 0) drawables.push(new Circle(p, 4 + rnd() * 12, { color: c }));
      else if (i % 3 === 1)
        drawables.push(new RotatedRectangle(p, V(8 + rnd() * 20, 6 + rnd() * 10), rnd() * 3, { color: c }));
      else drawables.push(new Capsule(p, V(p.x + 20 * rnd(), p.y + 20 * rnd()), 3 + rnd() * 4, { color: c }));
    }
    drawables.push(new CircleLight(V(80, 60), 0xffddaa, 120), new CircleLight(V(250, 150), 0x99bbff, 100));
    return { drawables };
  },
  ...lightScenes,
  ...reliefScenes,
  ...heightScenes,
};
