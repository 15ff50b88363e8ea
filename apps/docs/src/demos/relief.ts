import { Color, Vector2, WebGLRenderer } from 'three';
import {
  Capsule,
  Circle,
  CircleLight,
  DirectionalLight,
  LineLight,
  RoundedBox,
  runSdfAnimation,
  SdfRenderer,
} from 'three-sdf2d';
import type { DemoHost } from './types.js';

// Relief: shapes shaded as 2.5D surfaces from their own distance field, no normal maps. Domed
// planets circle a sun, so their lit side turns as they go; bevelled characters walk under a neon
// bar, lit on the edges that face it.
export default function relief({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    settings: {
      ambientLight: new Color(0.02, 0.02, 0.04),
      backgroundColor: new Color(0.35, 0.35, 0.42),
      // Sky light on the tops of the relief, a warm ground bounce below.
      hemisphereLight: { sky: new Color(0.05, 0.06, 0.12), ground: new Color(0.06, 0.03, 0.02) },
    },
  });
  const view = new Vector2(1000, (1000 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);
  const sunAt = new Vector2(0.36 * view.x, 0.62 * view.y);

  // The sun: a flat glowing disc with a light at its centre.
  sdf.add(new Circle(sunAt.clone(), 34, { color: 0xffd27a }), new CircleLight(sunAt.clone(), 0xffe0a0, 240));

  // Planets with a dome relief: a circle becomes a sphere lit from the sun's side.
  const planets = [
    { orbit: 120, speed: 0.9, body: new Circle(new Vector2(), 16, { color: 0xb0a090, relief: 'dome' }) },
    { orbit: 210, speed: 0.55, body: new Circle(new Vector2(), 30, { color: 0x4f86d9, relief: 'dome' }) },
    { orbit: 320, speed: 0.35, body: new Circle(new Vector2(), 24, { color: 0xd9704f, relief: 'dome' }) },
  ];
  const moon = new Circle(new Vector2(), 8, { color: 0xdddddd, relief: 'dome' });
  sdf.add(...planets.map((p) => p.body), moon);

  // Two characters with bevels: a robot (rounded box body, bevelled head) and a capsule creature.
  const bevel = (width: number) => ({ kind: 'bevel', width }) as const;
  const robotBody = new RoundedBox(new Vector2(), new Vector2(56, 70), 10, 0, {
    color: 0x9aa3ad,
    relief: bevel(9),
  });
  const robotHead = new Circle(new Vector2(), 20, { color: 0xc2c9d0, relief: bevel(6) });
  const creature = new Capsule(new Vector2(), new Vector2(), 22, { color: 0x6fbf5a, relief: 'dome' });
  const eye = new Circle(new Vector2(), 6, { color: 0xffffff, relief: 'dome' });
  sdf.add(robotBody, robotHead, creature, eye);

  // A neon bar above the walkway and faint moonlight from the top left.
  const groundY = 0.16 * view.y;
  sdf.add(
    new LineLight(
      new Vector2(0.6 * view.x, groundY + 170),
      new Vector2(0.95 * view.x, groundY + 170),
      0x55ddff,
      45,
      3,
    ),
    new DirectionalLight(new Vector2(1, -1), 0x8090c0, 0.12, 200),
  );

  sdf.addEventListener('render', ({ stats }) => drawn(stats));
  const animation = runSdfAnimation(sdf, ({ time }) => {
    for (const [i, p] of planets.entries()) {
      const a = time * p.speed + i * 2.1;
      // Flattened orbits, as if seen from a little above the plane.
      p.body.center.set(sunAt.x + p.orbit * Math.cos(a), sunAt.y + 0.45 * p.orbit * Math.sin(a));
    }
    const earth = planets[1]!.body.center;
    moon.center.set(earth.x + 52 * Math.cos(time * 2.2), earth.y + 30 * Math.sin(time * 2.2));

    const walk = (phase: number) => view.x * (0.78 + 0.14 * Math.sin(time * 0.4 + phase));
    const rx = walk(0);
    const bob = 4 * Math.abs(Math.sin(time * 3));
    robotBody.center.set(rx, groundY + 35 + bob);
    robotHead.center.set(rx, groundY + 92 + bob);
    const cx = walk(2.4);
    creature.from.set(cx - 26, groundY + 22);
    creature.to.set(cx + 26, groundY + 30 + 6 * Math.sin(time * 2));
    eye.center.set(cx + 22, groundY + 34 + 6 * Math.sin(time * 2));
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
