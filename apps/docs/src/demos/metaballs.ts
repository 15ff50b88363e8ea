import { Vector2, WebGLRenderer } from 'three';
import { CircleLight, MetaCircle, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// sdf-2d's metaballs scene: circles that melt into each other (smooth union) as they drift.
export default function metaballs({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, { settings: { lightCutoffDistance: 800 } });
  const view = new Vector2(1000, (1000 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  // Each ball orbits its own anchor on a Lissajous curve; neighbours drift in and out of contact.
  const balls = Array.from({ length: 14 }, (_, i) => {
    const anchor = new Vector2(((i % 7) + 0.5) * (view.x / 7), view.y * (i < 7 ? 0.36 : 0.64));
    const ball = new MetaCircle(anchor.clone(), 34 + 18 * Math.sin(i * 2.1), {
      color: i % 2 ? 0xd15652 : 0x4069a5,
    });
    return { ball, anchor, phase: i * 0.9, speed: 0.5 + 0.07 * (i % 5) };
  });
  sdf.add(...balls.map((b) => b.ball));

  const warm = new CircleLight(new Vector2(view.x * 0.25, view.y * 0.9), 0xffc98a, 160);
  const cool = new CircleLight(new Vector2(view.x * 0.8, view.y * 0.1), 0x8ac4ff, 140);
  sdf.add(warm, cool);

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, rendering.
  const animation = runSdfAnimation(sdf, ({ time }) => {
    for (const { ball, anchor, phase, speed } of balls) {
      ball.center.set(
        anchor.x + 70 * Math.sin(time * speed + phase),
        anchor.y + 60 * Math.sin(time * speed * 1.3 + phase * 2),
      );
    }
    warm.center.x = view.x * (0.5 + 0.4 * Math.sin(time * 0.4));
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
