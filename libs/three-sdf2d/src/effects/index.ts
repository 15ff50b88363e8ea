// Effects drawn over a finished frame; re-exported from the package root.
export { MotionBlur, type MotionBlurOptions } from './motion-blur.js';
export { MotionBlurPass } from './motion-blur-pass.js';
