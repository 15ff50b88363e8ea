import { Color, type ColorRepresentation, Vector2, WebGLRenderer } from 'three';
import {
  Capsule,
  circleLightDescriptor,
  defineLight,
  defineShape,
  Light,
  runSdfAnimation,
  SdfRenderer,
  Shape,
  type ShapeColorOptions,
} from 'three-sdf2d';
import type { DemoHost } from './types.js';

// A light type sdf-2d could not express: its colour turns with the angle around it. The GLSL
// returns the unshadowed radiance; three-sdf2d traces the soft shadow for any light type.
const wheelLightDescriptor = defineLight({
  name: 'wheelLight',
  properties: { center: 'position', color: 'color', intensity: 'float', phase: 'float' },
  glsl: `vec3 light(vec2 p, vec2 center, vec3 color, float intensity, float phase) {
  vec2 d = p - center;
  float hue = atan(d.y, d.x) / 6.2831853 + phase;
  vec3 wheel = clamp(abs(fract(hue + vec3(0.0, 2.0, 1.0) / 3.0) * 6.0 - 3.0) - 1.0, 0.0, 1.0);
  float f = length(d) / max(intensity, 1e-6) + 1.0;
  return color * wheel / (f * f);
}`,
});

class WheelLight extends Light {
  readonly descriptor = wheelLightDescriptor;
  constructor(
    center: Vector2,
    color: ColorRepresentation,
    intensity: number,
    /** Rotation of the colour wheel, in turns. */
    public phase = 0,
  ) {
    super(center, new Color(color), intensity);
  }
}

// A custom shape too: a ring. GLSL distance, property layout, and a CPU lower bound for tiling.
const ringDescriptor = defineShape<Ring>({
  name: 'ring',
  properties: { center: 'position', radius: 'float', width: 'float' },
  glsl: `float sdf(vec2 p, vec2 center, float radius, float width) {
  return abs(length(p - center) - radius) - width;
}`,
  lowerBound: (ring, p) => Math.abs(p.distanceTo(ring.center) - ring.radius) - ring.width,
});

class Ring extends Shape {
  readonly descriptor = ringDescriptor;
  constructor(
    public center: Vector2,
    public radius: number,
    public width: number,
    options?: ShapeColorOptions,
  ) {
    super(options);
  }
}

export default function customLight({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  // The lighting shader is compiled for exactly these light types.
  const sdf = new SdfRenderer(renderer, {
    lights: [circleLightDescriptor, wheelLightDescriptor],
    settings: { ambientLight: new Color(0.05, 0.05, 0.07), lightCutoffDistance: 900 },
  });
  const view = new Vector2(1000, (1000 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  const center = view.clone().multiplyScalar(0.5);
  const spokes = Array.from({ length: 9 }, (_, i) => {
    const a = (i / 9) * Math.PI * 2;
    const dir = new Vector2(Math.cos(a), Math.sin(a));
    return new Capsule(
      center.clone().addScaledVector(dir, 110),
      center.clone().addScaledVector(dir, 170),
      9,
      { color: 0xdddddd },
    );
  });
  const rings = [0.15, 0.85].map(
    (x) => new Ring(new Vector2(view.x * x, view.y * 0.5), 40, 8, { color: 0xbbbbbb }),
  );
  sdf.add(...spokes, ...rings);

  const wheel = new WheelLight(center.clone(), 0xffffff, 220);
  sdf.add(wheel);

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, rendering.
  const animation = runSdfAnimation(sdf, ({ time }) => {
    wheel.phase = time * 0.1;
    wheel.center.set(center.x + 40 * Math.cos(time * 0.7), center.y + 30 * Math.sin(time * 0.9));
    for (const ring of rings) ring.radius = 40 + 10 * Math.sin(time * 1.5); // fields are live
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
