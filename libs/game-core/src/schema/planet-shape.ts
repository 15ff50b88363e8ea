import type { PlanetNoise, PlanetShape } from '../sdf/planet.js';
import type { Vec2 } from '../sdf/shapes.js';

/** The parts of a {@link PlanetShape} that travel in `PlanetState.shape`; the rest is derived. */
interface PlanetShapeWire {
  x: number;
  y: number;
  radius: number;
  boundRadius: number;
  vertices: [number, number][];
  noise: PlanetNoise;
}

/** Encodes a planet's collision shape for `PlanetState.shape`. Numbers stay exact (JSON doubles). */
export function encodePlanetShape(shape: PlanetShape): string {
  const wire: PlanetShapeWire = {
    x: shape.x,
    y: shape.y,
    radius: shape.radius,
    boundRadius: shape.boundRadius,
    vertices: shape.vertices.map((v) => [v.x, v.y]),
    noise: shape.noise,
  };
  return JSON.stringify(wire);
}

/**
 * Decodes `PlanetState.shape` back into the exact {@link PlanetShape} the server collides with, so
 * `planetSdf(decodePlanetShape(state.shape), x, y)` matches the server's.
 *
 * @throws Error when the string is not a planet shape.
 */
export function decodePlanetShape(json: string): PlanetShape {
  const wire = JSON.parse(json) as PlanetShapeWire;
  if (!Array.isArray(wire?.vertices) || typeof wire.boundRadius !== 'number') {
    throw new Error('game-core: PlanetState.shape is not an encoded planet shape');
  }
  const vertices: Vec2[] = wire.vertices.map(([x, y]) => ({ x, y }));
  const xy = new Float64Array(vertices.length * 2);
  vertices.forEach((v, i) => {
    xy[i * 2] = v.x;
    xy[i * 2 + 1] = v.y;
  });
  const b = wire.boundRadius;
  return {
    x: wire.x,
    y: wire.y,
    radius: wire.radius,
    vertices,
    xy,
    noise: wire.noise,
    boundRadius: b,
    bbox: { minX: wire.x - b, minY: wire.y - b, maxX: wire.x + b, maxY: wire.y + b },
  };
}
