import { Vector2, WebGLRenderer } from 'three';
import { CircleLight, createNoiseTexture, InvertedTunnel, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// sdf-2d's tunnel scene: a winding cave carved out of rock, lit by lights that travel through it.
export default function tunnel({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const noise = createNoiseTexture(renderer, { scale: 15, amplitude: 1 });
  const sdf = new SdfRenderer(renderer, {
    settings: {
      textures: { noiseTexture: noise.texture },
      lightCutoffDistance: 600,
    },
  });
  const viewWidth = 1200;
  const viewHeight = (viewWidth * height) / width;
  sdf.setViewArea(new Vector2(0, 0), new Vector2(viewWidth, viewHeight));

  // A path across the view; each segment is a tapered tunnel between two control points.
  const path = Array.from(
    { length: 10 },
    (_, i) => new Vector2(-100 + i * 155, viewHeight * (0.5 + 0.28 * Math.sin(i * 1.4))),
  );
  const radii = path.map((_, i) => 55 + 30 * Math.sin(i * 2.3 + 1));
  for (let i = 0; i + 1 < path.length; i++) {
    sdf.add(
      new InvertedTunnel(path[i], path[i + 1], radii[i], radii[i + 1], {
        color: 0x8a6e5a,
        noiseAmplitude: 22,
      }),
    );
  }

  const lights = [0xff7033, 0x3399ff, 0x88ff66].map((color) => new CircleLight(new Vector2(), color, 110));
  sdf.add(...lights);

  /** A point `t` (0–1) of the way along the path. */
  const along = (t: number, target: Vector2): Vector2 => {
    const f = t * (path.length - 1);
    const i = Math.min(path.length - 2, Math.floor(f));
    return target.lerpVectors(path[i]!, path[i + 1]!, f - i);
  };

  // Tell the page a frame is on screen; it shows the stats and waits for every shader to compile.
  sdf.addEventListener('render', ({ stats }) => drawn(stats));

  // The loop of sdf-2d's runAnimation: quality autoscaler, context-loss recovery, rendering.
  const animation = runSdfAnimation(sdf, ({ time }) => {
    lights.forEach((light, k) => {
      // Each light takes 12 s to cross; they are spaced a third of the way apart.
      along((time / 12 + k / 3) % 1, light.center);
    });
  });

  return () => {
    animation.stop();
    sdf.dispose();
    noise.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
