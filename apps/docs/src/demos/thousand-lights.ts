import { Color, Vector2, WebGLRenderer } from 'three';
import { Circle, CircleLight, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// 1,024 circle lights drifting over 300 pebbles. Each light has a `range`, so every tile of the
// light pass loops only over the few lights that reach it: the count barely changes the cost.
export default function thousandLights({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    settings: { ambientLight: new Color(0.02, 0.02, 0.03), backgroundColor: new Color(0.7, 0.7, 0.75) },
  });
  const view = new Vector2(1600, (1600 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  // A fixed pseudo-random layout (golden-ratio sequences), so the demo looks the same every time.
  const at = (i: number, a: number, b: number) => new Vector2(((i * a) % 1) * view.x, ((i * b) % 1) * view.y);
  for (let i = 0; i < 300; i++)
    sdf.add(new Circle(at(i + 1, 0.618034, 0.754878), 6 + ((i * 7) % 10), { color: 0x556070 }));

  const lights = Array.from({ length: 1024 }, (_, i) => {
    const light = new CircleLight(new Vector2(), new Color().setHSL((i * 0.618) % 1, 0.9, 0.55), 8);
    light.range = 70;
    return light;
  });
  sdf.add(...lights);
  const homes = lights.map((_, i) => at(i + 1, 0.7548777, 0.5698403));

  sdf.addEventListener('render', ({ stats }) => drawn(stats));
  const animation = runSdfAnimation(sdf, ({ time }) => {
    lights.forEach((light, i) => {
      const t = time * 0.6 + i;
      light.center.set(homes[i]!.x + 30 * Math.cos(t), homes[i]!.y + 30 * Math.sin(1.3 * t));
    });
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
