import { Color, Vector2, WebGLRenderer } from 'three';
import { CircleLight, ColorfulCircle, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// Five thousand circles in a spinning galaxy. sdf-2d compiled a fixed number of objects per tile
// and silently dropped the rest; three-sdf2d splits crowded tiles and draws them in chunks.
const COUNT = 5000;

export default function thousands({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  // Colour per instance through the palette: one GPU type, many colours (broken in sdf-2d).
  const palette = Array.from({ length: 8 }, (_, i) => new Color().setHSL(i / 8, 0.7, 0.55));
  const sdf = new SdfRenderer(renderer, {
    settings: { palette, lightCutoffDistance: 1500, backgroundColor: new Color(0.5, 0.5, 0.6) },
  });
  const view = new Vector2(2000, (2000 * height) / width);
  sdf.setViewArea(view.clone().multiplyScalar(-0.5), view);

  // Stars on four logarithmic spiral arms; inner ones orbit faster (roughly Keplerian).
  let seed = 3;
  const random = () => {
    seed = (seed * 16807) % 2147483647;
    return seed / 2147483647;
  };
  const stars = Array.from({ length: COUNT }, (_, i) => {
    const radius = 40 + 900 * random() ** 0.7;
    const angle = (i % 4) * (Math.PI / 2) + Math.log(radius) * 2.2 + 0.5 * (random() - 0.5);
    const circle = new ColorfulCircle(new Vector2(), 2 + 5 * random(), i % palette.length);
    return { circle, radius, angle, speed: 12 / Math.sqrt(radius) };
  });
  sdf.add(...stars.map((s) => s.circle));

  const core = new CircleLight(new Vector2(0, 0), 0xfff0d0, 500);
  const wanderer = new CircleLight(new Vector2(), 0x66aaff, 250);
  sdf.add(core, wanderer);

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, rendering.
  const animation = runSdfAnimation(sdf, ({ time }) => {
    for (const s of stars) {
      const a = s.angle + time * s.speed * 0.2;
      s.circle.center.set(Math.cos(a) * s.radius, Math.sin(a) * s.radius * 0.8);
    }
    wanderer.center.set(Math.cos(time * 0.3) * 700, Math.sin(time * 0.3) * 400);
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
