import { Color, type ShaderMaterial, type WebGLRenderer } from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';

const clearColor = new Color();

/**
 * Base of every full-screen stage (light sums, GI, shading), as three's `Pass` is of its passes:
 * one `FullScreenQuad`, a draw counter the renderer's stats add up, a clear that keeps the
 * renderer's clear colour, `setSize` and `dispose`. A stage is `render(renderer, input, output)`
 * with its options given at construction; `name` names it in debuggers and timer hooks.
 */
export abstract class FullScreenPass {
  /** Draw calls of the last frame. */
  draws = 0;
  private readonly quad = new FullScreenQuad();

  constructor(
    /** Debug name (`three-sdf2d.<stage>`). */
    readonly name: string,
  ) {}

  /** Starts a frame: the draw counter restarts. */
  protected begin(): void {
    this.draws = 0;
  }

  /** Draws `material` over the bound target's viewport. */
  protected draw(renderer: WebGLRenderer, material: ShaderMaterial): void {
    this.quad.material = material;
    // The same program may draw again with new values (three re-uploads only when told).
    material.uniformsNeedUpdate = true;
    this.quad.render(renderer);
    this.draws++;
  }

  /** Clears the bound target's colour to `rgb`/`alpha`, restoring the renderer's clear colour. */
  protected clear(renderer: WebGLRenderer, rgb = 0x000000, alpha = 1): void {
    renderer.getClearColor(clearColor);
    const previousAlpha = renderer.getClearAlpha();
    renderer.setClearColor(rgb, alpha);
    renderer.clear(true, false, false);
    renderer.setClearColor(clearColor, previousAlpha);
  }

  /** Output size in pixels changed (stages that size targets by it override this). */
  setSize(_width: number, _height: number): void {}

  /** Compiles the stage's programs. */
  abstract compile(renderer: WebGLRenderer): Promise<unknown>;

  /** Frees the stage's GPU objects (the quad here; subclasses add their own). */
  dispose(): void {
    this.quad.dispose();
  }
}
