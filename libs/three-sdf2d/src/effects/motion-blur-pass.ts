import type { WebGLRenderer, WebGLRenderTarget } from 'three';
import { Pass } from 'three/addons/postprocessing/Pass.js';
import { MotionBlur, type MotionBlurOptions } from './motion-blur.js';

/**
 * {@link MotionBlur} as an EffectComposer pass: blends its input over the previous output.
 * Put it after `SdfPass` and before `OutputPass` (it works in the composer's linear targets).
 *
 * @example
 * ```ts
 * composer.addPass(new SdfPass(sdf));
 * composer.addPass(new MotionBlurPass(renderer, { amount: 0.3 }));
 * composer.addPass(new OutputPass());
 * ```
 */
export class MotionBlurPass extends Pass {
  readonly blur: MotionBlur;

  constructor(renderer: WebGLRenderer, options: MotionBlurOptions = {}) {
    super();
    this.needsSwap = true;
    this.blur = new MotionBlur(renderer, options);
  }

  /** Weight of the previous frame, 0–1. */
  get amount(): number {
    return this.blur.amount;
  }

  set amount(value: number) {
    this.blur.amount = value;
  }

  override render(
    _renderer: WebGLRenderer,
    writeBuffer: WebGLRenderTarget,
    readBuffer: WebGLRenderTarget,
  ): void {
    this.blur.apply(readBuffer.texture, this.renderToScreen ? null : writeBuffer);
  }

  override dispose(): void {
    this.blur.dispose();
  }
}
