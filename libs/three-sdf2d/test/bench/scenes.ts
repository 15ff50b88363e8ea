import { Vector2 } from 'three';
import { ViewTransform } from '../../src/coordinates.js';
import { Circle } from '../../src/drawables/circles.js';
import { CircleLight } from '../../src/lights/point-lights.js';
import { seededRandom } from '../random.js';

/**
 * The main-thread bench scenes of e2e/bench/pipeline.ts rebuilt in Node: `objects` circles of
 * radius 6–30 px spread over a 1920×1080 view, `lights` circle lights on a jittered grid with
 * `range`. Same sizes and densities (not the same random stream: this package's seeded PRNG).
 */
export function benchScene(objects: number, lights: number, range = 50, width = 1920, height = 1080) {
  const rnd = seededRandom(objects * 31 + 7);
  const shapes = Array.from(
    { length: objects },
    () => new Circle(new Vector2(rnd() * width, rnd() * height), 6 + rnd() * 24),
  );
  const cols = Math.max(1, Math.round(Math.sqrt((lights * width) / height)));
  const rows = Math.max(1, Math.ceil(lights / cols));
  const lightList = Array.from({ length: lights }, (_, i) => {
    const light = new CircleLight(
      new Vector2(((i % cols) + rnd()) * (width / cols), (Math.floor(i / cols) + rnd()) * (height / rows)),
    );
    light.range = range;
    return light;
  });
  const view = new ViewTransform();
  view.size.set(width, height);
  view.displaySize.set(width, height);
  return { shapes, lights: lightList, view, width, height };
}
