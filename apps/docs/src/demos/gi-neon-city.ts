import { Color, Vector2, WebGLRenderer } from 'three';
import { Circle, RotatedRectangle, runSdfAnimation, SdfRenderer } from 'three-sdf2d';
import type { DemoHost } from './types.js';

// A night street seen from above, lit by hundreds of emissive neon signs and nothing else. With
// radiance cascades a frame costs the same for 10 emitters or 1000: each sign is only a colour in
// the field's emission texture, which the cascades sample wherever their rays hit.
export default function giNeonCity({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const sdf = new SdfRenderer(renderer, {
    settings: {
      globalIllumination: true,
      giBounce: 0.4,
      ambientLight: new Color(0.02, 0.02, 0.035),
      backgroundColor: new Color(0.45, 0.45, 0.5),
    },
  });
  const view = new Vector2(1600, (1600 * height) / width);
  sdf.setViewArea(new Vector2(0, 0), view);

  // Seeded so every visit shows the same city.
  let seed = 7;
  const random = () => {
    seed = (seed * 16807) % 2147483647;
    return seed / 2147483647;
  };
  const hues = [0xff2a8a, 0x22ddff, 0xffcc33, 0x66ff44, 0xaa55ff, 0xff5522].map((h) => new Color(h));

  // Blocks of buildings between streets; every building wears a few signs on its walls.
  const signs: { shape: RotatedRectangle; phase: number; rate: number }[] = [];
  for (let bx = 0; bx < 6; bx++) {
    for (let by = 0; by < 4; by++) {
      const cx = (bx + 0.5) * (view.x / 6);
      const cy = (by + 0.5) * (view.y / 4);
      const w = view.x / 6 - 70;
      const h = view.y / 4 - 60;
      sdf.add(new RotatedRectangle(new Vector2(cx, cy), new Vector2(w, h), 0, { color: 0x4a4a58 }));
      for (let k = 0; k < 14; k++) {
        // A sign on one of the four walls, sticking out into the street.
        const side = Math.floor(random() * 4);
        const along = (random() - 0.5) * 0.85;
        const horizontal = side < 2;
        const x = horizontal ? cx + along * w : cx + (side === 2 ? -1 : 1) * (w / 2 + 4);
        const y = horizontal ? cy + (side === 0 ? -1 : 1) * (h / 2 + 4) : cy + along * h;
        const size = horizontal ? new Vector2(10 + random() * 18, 5) : new Vector2(5, 10 + random() * 18);
        const hue = hues[Math.floor(random() * hues.length)]!;
        const shape = new RotatedRectangle(new Vector2(x, y), size, 0, {
          color: hue,
          emission: hue,
          emissionIntensity: 2,
        });
        signs.push({ shape, phase: random() * 10, rate: 0.5 + random() * 3 });
        sdf.add(shape);
      }
    }
  }
  // A car with headlights drives down the middle street.
  const car = new RotatedRectangle(new Vector2(), new Vector2(34, 18), 0, { color: 0x777788 });
  const headlight = new Circle(new Vector2(), 4, { emission: new Color(1, 1, 0.85), emissionIntensity: 8 });
  sdf.add(car, headlight);

  sdf.addEventListener('render', ({ stats }) => drawn(stats));
  const animation = runSdfAnimation(sdf, ({ time }) => {
    // Some signs blink: changing an emission costs nothing more than changing a colour.
    for (const s of signs)
      s.shape.emissionIntensity = s.rate > 3 && Math.sin(time * s.rate + s.phase) < 0 ? 0.3 : 2;
    const x = ((time * 120) % (view.x + 200)) - 100;
    car.center.set(x, view.y / 2);
    headlight.center.set(x + 20, view.y / 2);
  });

  return () => {
    animation.stop();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
