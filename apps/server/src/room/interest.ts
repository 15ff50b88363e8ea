import { type Schema, StateView } from '@colyseus/schema';

/** Default view size until a client reports its own: the fair view of a 16:9 screen. */
export const DEFAULT_VIEW = { width: 3840, height: 2160 } as const;

/**
 * What one client currently sees: its StateView and the set of schema entities in it. Each patch
 * the room hands it the entities near the client's (fair-bounded) view; `update` adds the new ones
 * and removes the ones that left, so a client never keeps receiving far entities.
 */
export class ClientInterest {
  view = new StateView();
  private visible = new Set<Schema>();
  /** Requested view size in world units (already bounded by the fair view). */
  width: number = DEFAULT_VIEW.width;
  height: number = DEFAULT_VIEW.height;

  /** Replaces the visible set with `next`; returns how many entities were added and removed. */
  update(next: ReadonlySet<Schema>): { added: number; removed: number } {
    let added = 0;
    let removed = 0;
    for (const entity of this.visible) {
      if (!next.has(entity)) {
        // Entities deleted from the state are already gone from the view; removing is harmless.
        this.view.remove(entity);
        this.visible.delete(entity);
        removed++;
      }
    }
    for (const entity of next) {
      if (!this.visible.has(entity)) {
        this.view.add(entity);
        this.visible.add(entity);
        added++;
      }
    }
    return { added, removed };
  }

  /** True when `entity` is in this client's view. */
  sees(entity: Schema): boolean {
    return this.visible.has(entity);
  }

  /** Starts over with a fresh StateView (after a reconnection the new client needs its own). */
  reset(): StateView {
    this.view.dispose();
    this.view = new StateView();
    this.visible.clear();
    return this.view;
  }

  /** Releases the view's id in the encoder. */
  dispose(): void {
    this.view.dispose();
    this.visible.clear();
  }
}
