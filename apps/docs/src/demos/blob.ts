import { Color, Vector2, WebGLRenderer } from 'three';
import { CircleLight, Flashlight, Hexagon, MetaCircle, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// sdf-2d's blob scene: a soft character (metacircles that wobble together) walking among
// hexagonal rocks, sweeping a flashlight through the dark.
export default function blob({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    // A dark night, so the flashlight matters.
    settings: { lightCutoffDistance: 900, ambientLight: new Color(0.06, 0.04, 0.08) },
  });
  const view = new Vector2(700, (700 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  const body = new MetaCircle(new Vector2(), 40, { color: 0x52a540 });
  const head = new MetaCircle(new Vector2(), 28, { color: 0x52a540 });
  const feet = [
    new MetaCircle(new Vector2(), 16, { color: 0x3f8a30 }),
    new MetaCircle(new Vector2(), 16, { color: 0x3f8a30 }),
  ];
  sdf.add(body, head, ...feet);

  const rocks = [0.12, 0.3, 0.55, 0.72, 0.9].map(
    (x, i) =>
      new Hexagon(new Vector2(view.x * x, view.y * (0.25 + 0.5 * ((i * 0.37) % 1))), 30 + 12 * (i % 3), {
        color: 0x7a6f8f,
      }),
  );
  sdf.add(...rocks);

  const flashlight = new Flashlight(new Vector2(), 0xfff2cc, 260, new Vector2(1, 0), 20);
  const moon = new CircleLight(new Vector2(view.x * 0.85, view.y * 1.05), 0x6f7fbf, 140);
  // A faint light above the blob, so its soft outline reads even when the beam points away.
  const glow = new CircleLight(new Vector2(), 0x9fe08a, 60);
  sdf.add(flashlight, moon, glow);

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, rendering.
  const animation = runSdfAnimation(sdf, ({ time }) => {
    // Walk left and right across the view, bobbing a little with every step.
    const x = view.x * (0.5 + 0.38 * Math.sin(time * 0.35));
    const facing = Math.cos(time * 0.35) >= 0 ? 1 : -1;
    const y = view.y * 0.42 + 6 * Math.abs(Math.sin(time * 4));
    body.center.set(x, y);
    head.center.set(x + 8 * facing, y + 62 + 4 * Math.sin(time * 2.1));
    feet[0]!.center.set(x - 22 + 10 * Math.sin(time * 4), y - 58);
    feet[1]!.center.set(x + 22 - 10 * Math.sin(time * 4), y - 58);
    glow.center.set(x, y + 150);

    // The flashlight is held in front and sweeps up and down.
    flashlight.center.set(x + 40 * facing, y + 10);
    const angle = 0.5 * Math.sin(time * 0.9);
    flashlight.direction.set(facing * Math.cos(angle), Math.sin(angle));
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
