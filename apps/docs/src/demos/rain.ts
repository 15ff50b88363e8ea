import { Vector2, WebGLRenderer } from 'three';
import { CircleLight, Droplet, RoundedBox, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// sdf-2d's rain scene: droplets (tapered capsules) falling past two lamps, over a roof.
export default function rain({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    settings: { lightCutoffDistance: 700, lightPenetrationRatio: 0.9 },
  });
  const view = new Vector2(1000, (1000 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  // A fixed seed: the same rain every visit (and in the browser tests).
  let seed = 7;
  const random = () => {
    seed = (seed * 16807) % 2147483647;
    return seed / 2147483647;
  };

  const drops = Array.from({ length: 160 }, () => {
    const size = 2 + 4 * random();
    const drop = new Droplet(new Vector2(), new Vector2(), size * 0.3, size, { color: 0x9fc6ff });
    return {
      drop,
      x: random() * view.x,
      y: random() * view.y,
      speed: 500 + 400 * random(),
      length: size * 8,
    };
  });
  sdf.add(...drops.map((d) => d.drop));
  sdf.add(
    new RoundedBox(new Vector2(view.x * 0.5, 40), new Vector2(view.x * 0.7, 40), 16, 0, { color: 0x555566 }),
  );

  const lamps = [
    new CircleLight(new Vector2(view.x * 0.22, view.y * 0.45), 0xffd27a, 120),
    new CircleLight(new Vector2(view.x * 0.78, view.y * 0.6), 0x7ab8ff, 110),
  ];
  sdf.add(...lamps);

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, motion blur.
  const animation = runSdfAnimation(
    sdf,
    ({ time, delta }) => {
      for (const d of drops) {
        d.y -= d.speed * delta;
        if (d.y < -d.length) d.y += view.y + 2 * d.length; // wrap to the top
        const wind = 0.12 * Math.sin(time * 0.5);
        d.drop.to.set(d.x + wind * d.y, d.y);
        d.drop.from.set(d.drop.to.x - wind * d.length, d.y + d.length);
      }
      lamps[0]!.intensity = 120 + 25 * Math.sin(time * 7) * Math.sin(time * 1.3); // a flickering lamp
    },
    { motionBlur: 0.3 },
  ); // sdf-2d's default blur: each frame blends over the previous one

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
