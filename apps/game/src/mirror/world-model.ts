import { decodePlanetShape, type PlanetShape } from '@decla-red/game-core';

/** A planet as the client draws it: the exact collision shape and its live ownership. */
export interface PlanetModel {
  readonly id: string;
  readonly shape: PlanetShape;
  ownership: number;
}

/** A lamp light. */
export interface LampModel {
  readonly id: string;
  readonly x: number;
  readonly y: number;
  readonly color: string;
  readonly intensity: number;
}

/** Shape of the schema entries this reads (kept structural so tests need no Colyseus). */
export interface PlanetEntry {
  readonly id: string;
  readonly shape: string;
  readonly ownership: number;
}
export interface LampEntry {
  readonly id: string;
  readonly x: number;
  readonly y: number;
  readonly color: string;
  readonly intensity: number;
}

/**
 * Static world the client knows about: planets and lamps currently in its view. Shapes are decoded
 * once per planet (they never change within a round); ownership is refreshed every patch.
 */
export class WorldModel {
  readonly planets = new Map<string, PlanetModel>();
  readonly lamps = new Map<string, LampModel>();
  private shapeSources = new Map<string, string>();

  /** Mirrors the state's planets and lamps, decoding new shapes and dropping vanished entries. */
  update(planets: Iterable<PlanetEntry>, lamps: Iterable<LampEntry>): void {
    const seen = new Set<string>();
    for (const p of planets) {
      seen.add(p.id);
      const known = this.planets.get(p.id);
      if (known && this.shapeSources.get(p.id) === p.shape) {
        known.ownership = p.ownership;
        continue;
      }
      if (!p.shape) continue;
      try {
        this.planets.set(p.id, { id: p.id, shape: decodePlanetShape(p.shape), ownership: p.ownership });
        this.shapeSources.set(p.id, p.shape);
      } catch {
        // A malformed shape is skipped rather than breaking the frame.
      }
    }
    for (const id of this.planets.keys()) {
      if (!seen.has(id)) {
        this.planets.delete(id);
        this.shapeSources.delete(id);
      }
    }
    const seenLamps = new Set<string>();
    for (const l of lamps) {
      seenLamps.add(l.id);
      if (!this.lamps.has(l.id)) {
        this.lamps.set(l.id, { id: l.id, x: l.x, y: l.y, color: l.color, intensity: l.intensity });
      }
    }
    for (const id of this.lamps.keys()) if (!seenLamps.has(id)) this.lamps.delete(id);
  }

  clear(): void {
    this.planets.clear();
    this.lamps.clear();
    this.shapeSources.clear();
  }
}
