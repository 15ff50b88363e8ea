// Runtime helpers (frame loop, quality, context loss, insights); re-exported from the package root.
export {
  type AnimationCallback,
  type AnimationFrame,
  type AnimationHandle,
  type AnimationOptions,
  type FrameTimeListener,
  runAnimation,
  type VisibilitySource,
} from './animation.js';
export {
  QualityAutoscaler,
  type QualityAutoscalerEventMap,
  type QualityAutoscalerOptions,
  type QualityChangeReason,
} from './autoscaler.js';
export { type ContextLossEventMap, ContextLossHandler, type Rebuildable } from './context-loss.js';
export {
  type ContextLossSimulator,
  type ContextLossSimulatorOptions,
  simulateContextLoss,
} from './context-loss-simulator.js';
export { GpuTimer } from './gpu-timer.js';
export { type PassInsights, RendererInsights, type SdfInsights } from './insights.js';
export {
  createQualityLadder,
  type QualityLadder,
  type QualityLadderOptions,
  type QualityScales,
  relativeCost,
} from './quality-ladder.js';
export { runSdfAnimation, type SdfAnimation, type SdfAnimationOptions } from './sdf-animation.js';
