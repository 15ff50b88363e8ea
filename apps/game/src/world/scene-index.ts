import type { CharacterFrame, FrameState, PlanetFrame } from '../frame/frame.js';

type Listener = () => void;

function sameList(a: readonly string[], b: readonly string[]): boolean {
  return a.length === b.length && a.every((v, i) => v === b[i]);
}

/**
 * Which entities the scene holds, for React: components subscribe (useSyncExternalStore) and
 * re-render only when the set of planet, lamp or character ids changes, never for movement. Each
 * frame's entities are also indexed by id here, for the drawables that mutate themselves.
 */
export class SceneIndex {
  planets: readonly string[] = [];
  lamps: readonly string[] = [];
  characters: readonly string[] = [];
  readonly planetById = new Map<string, PlanetFrame>();
  readonly characterById = new Map<string, CharacterFrame>();
  frame: FrameState | null = null;
  private readonly listeners = new Set<Listener>();

  subscribe = (listener: Listener): (() => void) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  update(frame: FrameState): void {
    this.frame = frame;
    this.planetById.clear();
    for (const p of frame.planets) this.planetById.set(p.id, p);
    this.characterById.clear();
    for (const c of frame.characters) this.characterById.set(c.id, c);
    let changed = false;
    const planets = frame.planets.map((p) => p.id);
    if (!sameList(planets, this.planets)) {
      this.planets = planets;
      changed = true;
    }
    const lamps = frame.lamps.map((l) => l.id);
    if (!sameList(lamps, this.lamps)) {
      this.lamps = lamps;
      changed = true;
    }
    const characters = frame.characters.map((c) => c.id).sort();
    if (!sameList(characters, this.characters)) {
      this.characters = characters;
      changed = true;
    }
    if (changed) for (const l of this.listeners) l();
  }
}
