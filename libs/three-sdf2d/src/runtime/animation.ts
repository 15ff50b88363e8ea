/** One tick of {@link runAnimation}. Times are in seconds, like three's `Timer`. */
export interface AnimationFrame {
  /** Animation time: the sum of every (clamped) delta so far, so it never jumps. */
  readonly time: number;
  /**
   * Seconds since the previous tick, at most `maxDelta`; 0 on the first tick; after a hidden tab,
   * the previous frame's delta.
   */
  readonly delta: number;
  /** Real seconds since the previous tick, unclamped (for frame-rate statistics). */
  readonly rawDelta: number;
  /** Tick number, starting at 0. */
  readonly frame: number;
  /** True when `rawDelta` was clamped: the tab was hidden or the page stalled. */
  readonly resumed: boolean;
  /** True when the page was hidden at some point since the previous tick. */
  readonly wasHidden: boolean;
}

/** The part of `Document` the loop uses to notice a hidden tab. */
export interface VisibilitySource {
  readonly hidden: boolean;
  addEventListener(type: 'visibilitychange', listener: () => void): void;
  removeEventListener(type: 'visibilitychange', listener: () => void): void;
}

/** Returning `false` stops the loop; anything else (including `undefined`) keeps it going. */
export type AnimationCallback = (frame: AnimationFrame) => unknown;

/** Options of {@link runAnimation}; the scheduling hooks exist so tests can drive it by hand. */
export interface AnimationOptions {
  /**
   * Largest delta handed to the callback, in seconds. Longer gaps (a hidden tab, a debugger
   * pause) are clamped so simulations and tweens do not leap forward.
   * @defaultValue 0.1
   */
  maxDelta?: number;
  /** Called with the real frame duration after each tick (e.g. a `QualityAutoscaler`). */
  frameListener?: FrameTimeListener;
  /** @defaultValue `globalThis.requestAnimationFrame` */
  requestFrame?: (callback: (timestamp: number) => void) => number;
  /** @defaultValue `globalThis.cancelAnimationFrame` */
  cancelFrame?: (handle: number) => void;
  /** Clock in milliseconds. @defaultValue `performance.now` */
  now?: () => number;
  /** Where hidden-tab changes come from. @defaultValue `globalThis.document` when present */
  visibility?: VisibilitySource;
}

/** Receives real frame durations; {@link QualityAutoscaler} implements it. */
export interface FrameTimeListener {
  /** `frameMs` is the real duration of the last frame; `nowMs` the current clock. */
  addFrame(frameMs: number, nowMs: number): void;
  /** The measurement window is no longer representative (the tab was hidden). */
  discardWindow(nowMs: number): void;
}

/** Handle returned by {@link runAnimation}. */
export interface AnimationHandle {
  /** Stops the loop; safe to call more than once. */
  stop(): void;
  /** Whether the loop is still scheduled. */
  readonly running: boolean;
  /** Resolves when the loop ends (callback returned false or `stop()` was called). */
  readonly finished: Promise<void>;
}

/**
 * Calls `callback` once per animation frame until it returns `false` or the handle is stopped.
 *
 * @example
 * ```ts
 * const loop = runAnimation(({ time, delta }) => {
 *   circle.center.x += 100 * delta;
 *   renderer.render(scene, camera);
 *   return time < 10; // stop after ten seconds of animation
 * });
 * ```
 */
export function runAnimation(callback: AnimationCallback, options: AnimationOptions = {}): AnimationHandle {
  const maxDelta = options.maxDelta ?? 0.1;
  const requestFrame = options.requestFrame ?? ((cb) => globalThis.requestAnimationFrame(cb));
  const cancelFrame = options.cancelFrame ?? ((id) => globalThis.cancelAnimationFrame(id));
  const now = options.now ?? (() => performance.now());
  const listener = options.frameListener;
  const visibility: VisibilitySource | undefined =
    options.visibility ?? (typeof document === 'undefined' ? undefined : document);
  let hiddenSinceLastTick = visibility?.hidden ?? false;
  const onVisibility = (): void => {
    if (visibility?.hidden) hiddenSinceLastTick = true;
  };
  visibility?.addEventListener('visibilitychange', onVisibility);

  let running = true;
  let handle = 0;
  let last: number | undefined;
  let time = 0;
  let lastDelta = 1 / 60;
  let frame = 0;
  let resolveFinished: () => void = () => {};
  const finished = new Promise<void>((resolve) => {
    resolveFinished = resolve;
  });

  const stop = (): void => {
    if (!running) return;
    running = false;
    cancelFrame(handle);
    visibility?.removeEventListener('visibilitychange', onVisibility);
    resolveFinished();
  };

  const tick = (): void => {
    if (!running) return;
    const t = now();
    const rawDelta = last === undefined ? 0 : Math.max(0, (t - last) / 1000);
    const resumed = rawDelta > maxDelta;
    const wasHidden = hiddenSinceLastTick;
    hiddenSinceLastTick = visibility?.hidden ?? false;
    // Back from a hidden tab the scene continues as if one ordinary frame had passed.
    const delta =
      wasHidden && frame > 0 ? Math.min(lastDelta, rawDelta, maxDelta) : Math.min(rawDelta, maxDelta);
    if (!wasHidden) lastDelta = delta || lastDelta;
    last = t;
    time += delta;
    if (listener) {
      // A hidden-tab gap is not a frame the GPU spent: keep it out of the statistics. Slow frames
      // (longer than maxDelta) are real, though, and must reach the autoscaler.
      if (wasHidden) listener.discardWindow(t);
      else if (frame > 0) listener.addFrame(rawDelta * 1000, t);
    }
    // Schedule first so a throwing callback does not silently kill the loop on the next tick.
    handle = requestFrame(tick);
    let keepGoing: unknown;
    try {
      keepGoing = callback({ time, delta, rawDelta, frame, resumed, wasHidden });
    } catch (error) {
      stop();
      throw error;
    }
    frame += 1;
    if (keepGoing === false) stop();
  };

  handle = requestFrame(tick);
  return {
    stop,
    get running() {
      return running;
    },
    finished,
  };
}
