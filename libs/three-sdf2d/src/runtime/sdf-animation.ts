import { MotionBlur } from '../effects/motion-blur.js';
import type { SdfRenderer } from '../renderer.js';
import {
  type AnimationFrame,
  type AnimationHandle,
  type AnimationOptions,
  runAnimation,
} from './animation.js';
import { QualityAutoscaler, type QualityAutoscalerOptions } from './autoscaler.js';
import { ContextLossHandler } from './context-loss.js';
import { RendererInsights } from './insights.js';

/** Options of {@link runSdfAnimation}. */
export interface SdfAnimationOptions extends Omit<AnimationOptions, 'frameListener'> {
  /**
   * Quality autoscaling of `distanceScale` / `lightsScale`: `true` for sdf-2d's policy, options to
   * tune it, `false` to keep the settings as they are. @defaultValue true
   */
  autoscale?: boolean | Omit<QualityAutoscalerOptions, 'apply'>;
  /** Motion blur amount 0–1; 0 draws straight to the canvas. @defaultValue 0 */
  motionBlur?: number;
}

/** What {@link runSdfAnimation} set up; everything is live and can be changed while running. */
export interface SdfAnimation extends AnimationHandle {
  readonly autoscaler: QualityAutoscaler | null;
  readonly context: ContextLossHandler;
  readonly insights: RendererInsights;
  /** Present when `motionBlur` was above 0; set `amount` to change it. */
  readonly motionBlur: MotionBlur | null;
}

/**
 * The counterpart of sdf-2d's `runAnimation`: a requestAnimationFrame loop around an
 * {@link SdfRenderer} with the quality autoscaler, context-loss recovery, insights and optional
 * motion blur wired in. `update` moves the scene (return false to stop); the helper renders.
 *
 * @example
 * ```ts
 * const animation = runSdfAnimation(sdf, ({ time }) => {
 *   circle.center.x = 400 + 200 * Math.sin(time);
 * });
 * animation.autoscaler?.addEventListener('change', (e) => console.log(e.scales));
 * ```
 */
export function runSdfAnimation(
  sdf: SdfRenderer,
  update: (frame: AnimationFrame) => unknown,
  options: SdfAnimationOptions = {},
): SdfAnimation {
  const { autoscale = true, motionBlur = 0, ...loopOptions } = options;
  const context = new ContextLossHandler(sdf.renderer).add(sdf);
  const insights = new RendererInsights(sdf);
  const blur = motionBlur > 0 ? new MotionBlur(sdf.renderer, { amount: motionBlur }) : null;
  const autoscaler =
    autoscale === false
      ? null
      : new QualityAutoscaler({
          ...(autoscale === true ? {} : autoscale),
          apply: (scales) => sdf.setSettings(scales),
        });
  const loop = runAnimation(
    (frame) => {
      const keepGoing = update(frame);
      context.guard(() => (blur ? blur.render((target) => sdf.render(target)) : sdf.render()));
      return keepGoing;
    },
    autoscaler ? { ...loopOptions, frameListener: autoscaler } : loopOptions,
  );
  void loop.finished.then(() => {
    context.dispose();
    insights.dispose();
    blur?.dispose();
  });
  return {
    stop: () => loop.stop(),
    get running() {
      return loop.running;
    },
    finished: loop.finished,
    autoscaler,
    context,
    insights,
    motionBlur: blur,
  };
}
