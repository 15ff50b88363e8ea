import type { WebGLRenderer } from 'three';

/** Options of {@link simulateContextLoss}; defaults are sdf-2d's simulator. */
export interface ContextLossSimulatorOptions {
  /** First loss after this many ms. @defaultValue 1000 */
  firstAfter?: number;
  /** The context stays lost for a random time up to this, ms. @defaultValue 1500 */
  maxLost?: number;
  /** Time between a restore and the next loss, ms. @defaultValue 1000 */
  interval?: number;
  /** Stop after this many cycles. @defaultValue Infinity */
  cycles?: number;
  /** @defaultValue Math.random */
  random?: () => number;
}

/** Handle of {@link simulateContextLoss}. */
export interface ContextLossSimulator {
  /** Completed lose/restore cycles. */
  readonly cycles: number;
  /** Stops; a lost context is restored first. */
  stop(): void;
}

/**
 * Development aid (sdf-2d's `enableContextLostSimulator`): loses and restores the WebGL context
 * at random through WEBGL_lose_context, again and again, to flush out context-loss bugs.
 *
 * @example
 * ```ts
 * if (location.hash === '#chaos') simulateContextLoss(renderer);
 * ```
 */
export function simulateContextLoss(
  renderer: WebGLRenderer,
  options: ContextLossSimulatorOptions = {},
): ContextLossSimulator {
  const { firstAfter = 1000, maxLost = 1500, interval = 1000, cycles = Number.POSITIVE_INFINITY } = options;
  const random = options.random ?? Math.random;
  const ext = renderer.getContext().getExtension('WEBGL_lose_context');
  if (!ext) throw new Error('three-sdf2d: simulateContextLoss needs the WEBGL_lose_context extension.');
  let done = 0;
  let stopped = false;
  let lost = false;
  let timer: ReturnType<typeof setTimeout> | undefined;

  const lose = (): void => {
    if (stopped || done >= cycles) return;
    lost = true;
    ext.loseContext();
    // Restoring is only allowed after the lost event was dispatched, hence a timer, never sync.
    timer = setTimeout(restore, Math.max(1, random() * maxLost));
  };
  const restore = (): void => {
    lost = false;
    ext.restoreContext();
    done++;
    if (!stopped) timer = setTimeout(lose, interval);
  };
  timer = setTimeout(lose, firstAfter);

  return {
    get cycles() {
      return done;
    },
    stop() {
      stopped = true;
      clearTimeout(timer);
      if (lost) setTimeout(restore, 1);
    },
  };
}
