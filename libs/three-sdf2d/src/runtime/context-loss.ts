import { EventDispatcher, type WebGLRenderer } from 'three';

/** Something that owns GPU resources and can recreate them: {@link SdfRenderer} is one. */
export interface Rebuildable {
  /** Recreates every render target, texture and program. */
  rebuild(): void;
  /** Optional asynchronous warm-up after the rebuild (e.g. parallel shader compilation). */
  compile?(): Promise<void>;
}

/** Events of {@link ContextLossHandler}. */
export interface ContextLossEventMap {
  lost: object;
  /** Every registered object was rebuilt; `compiled` resolves when they finished compiling. */
  restored: { compiled: Promise<void> };
}

/**
 * Makes a WebGL context loss invisible to the application: while the context is lost,
 * {@link guard} skips rendering and swallows the errors a lost context causes; after
 * `webglcontextrestored` every registered object is rebuilt (settings, view and scene are plain
 * JavaScript state and survive).
 *
 * three.js already re-creates its own GL objects lazily after a restore and re-uploads textures
 * that keep their data, but the pixels of render targets are gone and in-flight compiles are lost;
 * rebuilding the SDF renderer re-creates its targets, palette and shader variants cleanly.
 *
 * @example
 * ```ts
 * const context = new ContextLossHandler(renderer).add(sdf);
 * runAnimation(() => context.guard(() => sdf.render()));
 * ```
 */
export class ContextLossHandler extends EventDispatcher<ContextLossEventMap> {
  private readonly objects = new Set<Rebuildable>();
  private isLost: boolean;
  private readonly canvas: HTMLCanvasElement;
  /** Number of completed lose/restore cycles. */
  restoreCount = 0;

  constructor(readonly renderer: WebGLRenderer) {
    super();
    this.canvas = renderer.domElement;
    this.isLost = renderer.getContext().isContextLost();
    this.canvas.addEventListener('webglcontextlost', this.onLost);
    this.canvas.addEventListener('webglcontextrestored', this.onRestored);
  }

  /** Whether the context is lost right now. */
  get lost(): boolean {
    return this.isLost;
  }

  /** Registers objects to rebuild after a restore. */
  add(...objects: Rebuildable[]): this {
    for (const o of objects) this.objects.add(o);
    return this;
  }

  remove(...objects: Rebuildable[]): this {
    for (const o of objects) this.objects.delete(o);
    return this;
  }

  /**
   * Runs `draw` unless the context is lost. An exception thrown because the context went away
   * mid-frame is swallowed (returns undefined); any other exception propagates.
   */
  guard<T>(draw: () => T): T | undefined {
    if (this.isLost) return undefined;
    try {
      return draw();
    } catch (error) {
      if (this.isLost || this.renderer.getContext().isContextLost()) return undefined;
      throw error;
    }
  }

  /** Stops listening to the canvas. */
  dispose(): void {
    this.canvas.removeEventListener('webglcontextlost', this.onLost);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored);
    this.objects.clear();
  }

  private readonly onLost = (event: Event): void => {
    event.preventDefault(); // without this the browser never restores the context
    if (this.isLost) return;
    this.isLost = true;
    this.dispatchEvent({ type: 'lost' });
  };

  private readonly onRestored = (): void => {
    // three's own restore listener was added when the renderer was created, so it ran first and
    // the renderer has a fresh GL state; now our objects can allocate again.
    const compiles: Promise<void>[] = [];
    for (const o of this.objects) {
      o.rebuild();
      // A compile interrupted by another loss rejects or never settles; neither may surface.
      if (o.compile) compiles.push(o.compile().catch(() => undefined));
    }
    this.isLost = false;
    this.restoreCount++;
    this.dispatchEvent({ type: 'restored', compiled: Promise.all(compiles).then(() => undefined) });
  };
}
