import { ShaderMaterial, type Texture, Vector2, type WebGLRenderer, type WebGLRenderTarget } from 'three';
import { FullScreenQuad } from 'three/addons/postprocessing/Pass.js';
import { halfFloatTarget } from '../textures/half-float-target.js';

const vertexShader = /* glsl */ `
varying vec2 vUv;
void main() {
  vUv = uv;
  gl_Position = vec4(position.xy, 0.0, 1.0);
}`;

// GLSL 1 style so three adds its colour-space conversion for whatever target is bound.
const blendShader = /* glsl */ `
uniform sampler2D current;
uniform sampler2D previous;
uniform float amount;
varying vec2 vUv;
void main() {
  // Clamp to the displayable range first: blending HDR values would let bright pixels linger.
  vec4 now = clamp(texture2D(current, vUv), 0.0, 1.0);
  gl_FragColor = amount > 0.0 ? mix(now, texture2D(previous, vUv), amount) : now;
}`;

const copyShader = /* glsl */ `
uniform sampler2D source;
varying vec2 vUv;
void main() {
  gl_FragColor = texture2D(source, vUv);
  #include <colorspace_fragment>
}`;

/** Options of {@link MotionBlur}. */
export interface MotionBlurOptions {
  /** Weight of the previous frame, 0 (off) to 1 (frozen). @defaultValue 0.3 (sdf-2d's motionBlur) */
  amount?: number;
}

const size = new Vector2();

/**
 * Motion blur by blending each frame over the previous one (sdf-2d's motionBlur):
 * `output = mix(frame, previous output, amount)`. The history lives in a half-float target that is
 * resampled, not cleared, when the output size changes, so a resize does not flash; after a
 * context restore the history is dropped (its pixels are gone) and the next frame is sharp.
 *
 * @example
 * ```ts
 * const blur = new MotionBlur(renderer, { amount: 0.3 });
 * runAnimation(() => blur.render((target) => sdf.render(target)));
 * ```
 */
export class MotionBlur {
  /** Weight of the previous frame, clamped to 0–1 when used. */
  amount: number;
  private readonly input = halfFloatTarget('three-sdf2d.motionBlur.input');
  private history = [
    halfFloatTarget('three-sdf2d.motionBlur.a'),
    halfFloatTarget('three-sdf2d.motionBlur.b'),
  ];
  private latest = 0;
  private valid = false;
  private readonly blend = new ShaderMaterial({
    name: 'three-sdf2d.motionBlur',
    vertexShader,
    fragmentShader: blendShader,
    uniforms: { current: { value: null }, previous: { value: null }, amount: { value: 0 } },
    depthTest: false,
    depthWrite: false,
  });
  private readonly copy = new ShaderMaterial({
    name: 'three-sdf2d.motionBlur.copy',
    vertexShader,
    fragmentShader: copyShader,
    uniforms: { source: { value: null } },
    depthTest: false,
    depthWrite: false,
  });
  private readonly quad = new FullScreenQuad();

  constructor(
    readonly renderer: WebGLRenderer,
    options: MotionBlurOptions = {},
  ) {
    this.amount = options.amount ?? 0.3;
    renderer.domElement.addEventListener('webglcontextrestored', this.reset);
  }

  /** The blurred image of the last frame (half-float, linear). */
  get texture(): Texture {
    return (this.history[this.latest] as WebGLRenderTarget).texture;
  }

  /**
   * Lets `draw` render the frame into an internal target of the output's size, then blends it
   * over the history and writes the result to `output` (null: the canvas).
   */
  render(draw: (target: WebGLRenderTarget) => void, output: WebGLRenderTarget | null = null): void {
    this.outputSize(output);
    if (this.input.width !== size.x || this.input.height !== size.y) this.input.setSize(size.x, size.y);
    draw(this.input);
    this.apply(this.input.texture, output);
  }

  /** Blends `frame` over the history and writes the result to `output` (null: the canvas). */
  apply(frame: Texture, output: WebGLRenderTarget | null = null): void {
    const r = this.renderer;
    this.outputSize(output);
    this.resizeHistory(size.x, size.y);
    const previous = this.history[this.latest] as WebGLRenderTarget;
    const next = this.history[1 - this.latest] as WebGLRenderTarget;
    const u = this.blend.uniforms;
    (u.current as { value: Texture | null }).value = frame;
    (u.previous as { value: Texture | null }).value = previous.texture;
    (u.amount as { value: number }).value = this.valid ? Math.min(1, Math.max(0, this.amount)) : 0;
    const before = r.getRenderTarget();
    r.setRenderTarget(next);
    this.draw(this.blend);
    this.latest = 1 - this.latest;
    this.valid = true;
    (this.copy.uniforms.source as { value: Texture | null }).value = next.texture;
    r.setRenderTarget(output);
    this.draw(this.copy);
    r.setRenderTarget(before);
  }

  /** Forgets the history: the next frame is shown unblurred (e.g. after a camera cut). */
  readonly reset = (): void => {
    this.valid = false;
  };

  dispose(): void {
    this.renderer.domElement.removeEventListener('webglcontextrestored', this.reset);
    this.input.dispose();
    for (const t of this.history) t.dispose();
    this.blend.dispose();
    this.copy.dispose();
    this.quad.dispose();
  }

  private outputSize(output: WebGLRenderTarget | null): void {
    if (output) size.set(output.width, output.height);
    else this.renderer.getDrawingBufferSize(size);
  }

  /** Resamples the latest history into the new size so the blur carries on across a resize. */
  private resizeHistory(width: number, height: number): void {
    const latest = this.history[this.latest] as WebGLRenderTarget;
    if (latest.width === width && latest.height === height) return;
    const other = this.history[1 - this.latest] as WebGLRenderTarget;
    other.setSize(width, height);
    if (this.valid) {
      (this.copy.uniforms.source as { value: Texture | null }).value = latest.texture;
      const before = this.renderer.getRenderTarget();
      this.renderer.setRenderTarget(other);
      this.draw(this.copy);
      this.renderer.setRenderTarget(before);
    }
    latest.setSize(width, height);
    this.latest = 1 - this.latest; // the resampled copy is now the history
  }

  private draw(material: ShaderMaterial): void {
    this.quad.material = material;
    this.quad.render(this.renderer);
  }
}
