import type { WebGLRenderer, WebGLRenderTarget } from 'three';
import { ShaderMaterial } from 'three';
import { FullScreenQuad, Pass } from 'three/examples/jsm/postprocessing/Pass.js';
import { CopyShader } from 'three/examples/jsm/shaders/CopyShader.js';
import type { SdfRenderer } from './renderer.js';

/**
 * An EffectComposer pass drawing an {@link SdfRenderer}'s scene. With an opaque background it
 * replaces the image; with `settings.backgroundOpacity < 1` it first copies the input and blends
 * the SDF scene over it, so ordinary three.js content can show through.
 *
 * @example
 * ```ts
 * composer.addPass(new RenderPass(scene, camera));
 * composer.addPass(new SdfPass(sdf));
 * composer.addPass(new OutputPass());
 * ```
 */
export class SdfPass extends Pass {
  private readonly copy = new FullScreenQuad(
    new ShaderMaterial({
      name: 'three-sdf2d.copy',
      uniforms: { tDiffuse: { value: null }, opacity: { value: 1 } },
      vertexShader: CopyShader.vertexShader,
      fragmentShader: CopyShader.fragmentShader,
      depthTest: false,
      depthWrite: false,
    }),
  );

  constructor(readonly sdf: SdfRenderer) {
    super();
    this.needsSwap = true;
  }

  override setSize(width: number, height: number): void {
    // The composer passes drawing-buffer pixels; the SDF renderer wants CSS pixels + ratio.
    const ratio = this.sdf.renderer.getPixelRatio();
    this.sdf.setSize(width / ratio, height / ratio, ratio);
  }

  override render(
    renderer: WebGLRenderer,
    writeBuffer: WebGLRenderTarget,
    readBuffer: WebGLRenderTarget,
  ): void {
    const target = this.renderToScreen ? null : writeBuffer;
    if (this.sdf.settings.backgroundOpacity < 1) {
      (this.copy.material as ShaderMaterial).uniforms['tDiffuse']!.value = readBuffer.texture;
      renderer.setRenderTarget(target);
      this.copy.render(renderer);
    }
    this.sdf.render(target);
  }

  override dispose(): void {
    this.copy.material.dispose();
    this.copy.dispose();
  }
}
