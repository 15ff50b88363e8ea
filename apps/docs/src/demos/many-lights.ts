import { Color, Vector2, WebGLRenderer } from 'three';
import { CircleLight, Flashlight, RoundedBox, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// Sixty-four lights (32 circle lights and 32 flashlights) dancing between pillars, every one
// casting soft shadows. The lighting pass costs pixels × lights × shadow steps.
export default function manyLights({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    settings: {
      lightCutoffDistance: 600,
      ambientLight: new Color(0.03, 0.03, 0.05),
      backgroundColor: new Color(0.8, 0.8, 0.8),
    },
  });
  const view = new Vector2(1600, (1600 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  // A grid of pillars to cast shadows.
  for (let i = 0; i < 7; i++) {
    for (let j = 0; j < 3; j++) {
      const center = new Vector2(((i + 0.5) / 7) * view.x, ((j + 0.5) / 3) * view.y);
      sdf.add(new RoundedBox(center, new Vector2(50, 50), 10, (i + j) * 0.4, { color: 0x444455 }));
    }
  }

  const color = (i: number) => new Color().setHSL((i * 0.618) % 1, 0.9, 0.5);
  const dots = Array.from({ length: 32 }, (_, i) => new CircleLight(new Vector2(), color(i), 28));
  const beams = Array.from(
    { length: 32 },
    (_, i) => new Flashlight(new Vector2(), color(i + 32), 90, new Vector2(1, 0), 10),
  );
  sdf.add(...dots, ...beams);

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, rendering.
  const animation = runSdfAnimation(sdf, ({ time }) => {
    dots.forEach((light, i) => {
      // Each circle light runs its own Lissajous path over the whole view.
      const t = time * (0.15 + 0.01 * i) + i;
      light.center.set(view.x * (0.5 + 0.47 * Math.sin(t * 1.1)), view.y * (0.5 + 0.45 * Math.sin(t * 1.7)));
    });
    beams.forEach((light, i) => {
      // Flashlights stand on a ring and turn like lighthouses.
      const a = (i / beams.length) * Math.PI * 2;
      light.center.set(view.x * (0.5 + 0.42 * Math.cos(a)), view.y * (0.5 + 0.42 * Math.sin(a)));
      const turn = time * 0.8 + i;
      light.direction.set(Math.cos(turn), Math.sin(turn));
    });
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
