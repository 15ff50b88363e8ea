import type { CharacterFrame, FrameState, LampFrame, PlanetFrame } from '../frame/frame.js';

type Listener = () => void;

/** Whether `list` holds exactly the ids of `items`, in order (no allocation). */
function sameIds(list: readonly string[], items: readonly { readonly id: string }[]): boolean {
  if (list.length !== items.length) return false;
  for (let i = 0; i < list.length; i++) if (list[i] !== (items[i] as { id: string }).id) return false;
  return true;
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
  readonly lampById = new Map<string, LampFrame>();
  readonly characterById = new Map<string, CharacterFrame>();
  frame: FrameState | null = null;
  private readonly listeners = new Set<Listener>();

  subscribe = (listener: Listener): (() => void) => {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  };

  /**
   * Takes this frame's entities. Allocates nothing while the sets of ids stay the same: the id
   * lists are compared in place and rebuilt (and the listeners told) only when they change.
   */
  update(frame: FrameState): void {
    this.frame = frame;
    this.planetById.clear();
    for (const p of frame.planets) this.planetById.set(p.id, p);
    this.lampById.clear();
    for (const l of frame.lamps) this.lampById.set(l.id, l);
    this.characterById.clear();
    for (const c of frame.characters) this.characterById.set(c.id, c);
    let changed = false;
    if (!sameIds(this.planets, frame.planets)) {
      this.planets = frame.planets.map((p) => p.id);
      changed = true;
    }
    if (!sameIds(this.lamps, frame.lamps)) {
      this.lamps = frame.lamps.map((l) => l.id);
      changed = true;
    }
    // Characters come in any order: the same count and every listed id present is the same set.
    let same = this.characters.length === frame.characters.length;
    for (let i = 0; same && i < this.characters.length; i++)
      same = this.characterById.has(this.characters[i] as string);
    if (!same) {
      this.characters = frame.characters.map((c) => c.id).sort();
      changed = true;
    }
    if (changed) for (const l of this.listeners) l();
  }
}
