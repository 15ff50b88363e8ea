import { Color, Vector2, WebGLRenderer } from 'three';
import { Capsule, Circle, LineLight, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// Neon signs: LineLights are glowing tubes whose soft shadows come from their whole length. A
// laser sweeps across; posts and a wandering ball cast shadows from every tube.
export default function neon({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    settings: { ambientLight: new Color(0.01, 0.01, 0.02), backgroundColor: new Color(0.55, 0.55, 0.6) },
  });
  const view = new Vector2(1600, (1600 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);
  const V = (x: number, y: number) => new Vector2(x * view.x, y * view.y);

  // An "N" in pink and a bar in cyan, each tube a LineLight.
  const tube = (from: Vector2, to: Vector2, color: number) => new LineLight(from, to, color, 40, 4);
  const signs = [
    tube(V(0.15, 0.62), V(0.15, 0.85), 0xff2a8a),
    tube(V(0.15, 0.85), V(0.27, 0.62), 0xff2a8a),
    tube(V(0.27, 0.62), V(0.27, 0.85), 0xff2a8a),
    tube(V(0.55, 0.8), V(0.85, 0.8), 0x22ddff),
  ];
  const laser = tube(V(0.1, 0.15), V(0.9, 0.25), 0x66ff44);
  laser.radius = 1.5;
  sdf.add(...signs, laser);
  for (let i = 0; i < 6; i++)
    sdf.add(new Capsule(V(0.2 + i * 0.12, 0.4), V(0.2 + i * 0.12, 0.5), 10, { color: 0x333340 }));
  const ball = new Circle(V(0.5, 0.6), 28, { color: 0x888890 });
  sdf.add(ball);

  sdf.addEventListener('render', ({ stats }) => drawn(stats));
  const animation = runSdfAnimation(sdf, ({ time }) => {
    ball.center.set(
      view.x * (0.5 + 0.3 * Math.sin(time * 0.5)),
      view.y * (0.6 + 0.08 * Math.sin(time * 1.1)),
    );
    const y = 0.2 + 0.12 * Math.sin(time * 0.7);
    laser.center.set(0.1 * view.x, y * view.y);
    laser.to.set(0.9 * view.x, (0.4 - y) * view.y + 0.1 * view.y);
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
