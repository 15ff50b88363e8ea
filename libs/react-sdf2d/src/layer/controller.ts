import {
  type Camera,
  HalfFloatType,
  LinearSRGBColorSpace,
  type Scene,
  Vector2,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import {
  ContextLossHandler,
  createQualityLadder,
  type Drawable,
  MotionBlur,
  QualityAutoscaler,
  type QualityAutoscalerOptions,
  type QualityLadder,
  type QualityScales,
  RendererInsights,
  SdfRenderer,
  type SdfRendererOptions,
  type SdfSettings,
} from 'three-sdf2d';
import { frameOrthographic } from './camera.js';
import { FrameClock } from './frame-clock.js';
import { resolveViewArea, type SdfViewArea, sameView } from './view-area.js';

/** Options of {@link SdfLayerController}; fixed for its lifetime (a change needs a new controller). */
export interface SdfLayerControllerOptions {
  /** Shape and light types, palette size: three-sdf2d's constructor options. */
  renderer?: Omit<SdfRendererOptions, 'settings' | 'width' | 'height' | 'pixelRatio'>;
  /** Initial settings. */
  settings?: Partial<SdfSettings>;
  /**
   * Trade render scales for frame rate with three-sdf2d's QualityAutoscaler (its options, or true for
   * its defaults). It only learns from continuous frames, never from `frameloop="demand"` gaps.
   * @defaultValue true
   */
  autoscale?: boolean | Omit<QualityAutoscalerOptions, 'apply'>;
  /** Asks the host loop for a frame (r3f's `invalidate`); called after anything visible changed. */
  invalidate?: () => void;
}

const bottomLeft = new Vector2();
const viewSize = new Vector2();

/**
 * The React-free core of `<SdfLayer>`: owns one {@link SdfRenderer} (and, in texture mode, its render
 * target), keeps its size and view area, and draws a frame on request. Components only forward props.
 * `dispose()` is idempotent, so StrictMode's mount → unmount → mount cannot free twice.
 */
export class SdfLayerController {
  /** The three-sdf2d renderer; mutate `settings` or call its methods freely. */
  readonly sdf: SdfRenderer;
  /** The quality autoscaler, or null when `autoscale` is false. */
  readonly autoscaler: QualityAutoscaler | null;
  /** Frame timing of the rendered frames (feeds the autoscaler, continuous frames only). */
  readonly clock: FrameClock;
  /** three-sdf2d's insights (GPU time per pass, fps, tiles); `get()` is null during context loss. */
  readonly insights: RendererInsights;
  /** Skips frames while the context is lost and rebuilds the renderer after a restore. */
  readonly contextLoss: ContextLossHandler;
  /**
   * Weight of the previous frame for motion blur (sdf-2d's `motionBlur`), 0 = off. The blur's
   * targets are created when it is first used.
   */
  motionBlur = 0;
  private blur: MotionBlur | null = null;
  private readonly requestFrame: () => void;
  private view: SdfViewArea | undefined;
  private cssWidth = 1;
  private cssHeight = 1;
  private pixelRatio = 1;
  private target: WebGLRenderTarget | null = null;
  private disposed = false;
  private readonly onCompiled = (): void => this.invalidate();
  /** Whether the autoscaler's ladder scales GI (null: the user's own ladder, left alone). */
  private ladderGi: boolean | null;

  constructor(
    readonly gl: WebGLRenderer,
    options: SdfLayerControllerOptions = {},
  ) {
    this.sdf = new SdfRenderer(gl, { ...options.renderer, settings: { ...options.settings } });
    this.requestFrame = options.invalidate ?? (() => {});
    const autoscale = options.autoscale ?? true;
    const ownLadder = autoscale !== true && autoscale !== false && autoscale.ladder !== undefined;
    this.ladderGi = ownLadder ? null : this.sdf.settings.globalIllumination;
    this.autoscaler = autoscale
      ? new QualityAutoscaler({
          ...(giLadder(this.sdf) ?? {}),
          ...(autoscale === true ? {} : autoscale),
          apply: (scales) => this.setSettings(scales),
        })
      : null;
    this.clock = new FrameClock(this.autoscaler);
    this.insights = new RendererInsights(this.sdf);
    this.contextLoss = new ContextLossHandler(gl).add(this.sdf);
    this.contextLoss.addEventListener('restored', this.onCompiled);
    // Variants compile in the background; with frameloop="demand" nobody else would redraw.
    this.sdf.addEventListener('compiled', this.onCompiled);
  }

  /** Whether {@link dispose} ran. */
  get isDisposed(): boolean {
    return this.disposed;
  }

  /** Requests a frame from the host loop. */
  invalidate(): void {
    if (!this.disposed) this.requestFrame();
  }

  add(drawable: Drawable): void {
    this.sdf.add(drawable);
    this.invalidate();
  }

  remove(drawable: Drawable): void {
    this.sdf.remove(drawable);
    this.invalidate();
  }

  /** Merges settings and requests a frame. */
  setSettings(settings: Partial<SdfSettings>): void {
    this.sdf.setSettings(settings);
    this.invalidate();
  }

  /** CSS size of the output and the device pixel ratio. */
  setSize(width: number, height: number, pixelRatio: number): void {
    this.cssWidth = width;
    this.cssHeight = height;
    this.pixelRatio = pixelRatio;
    this.sdf.setSize(width, height, pixelRatio);
    this.applyView();
  }

  /** The world rectangle to show (see {@link SdfViewArea}); re-resolved on every resize. */
  setView(view: SdfViewArea | undefined): void {
    // An inline `view={{ ... }}` is a new object at every render; equal contents change nothing.
    if (sameView(this.view, view)) return;
    this.view = view;
    this.applyView();
  }

  private applyView(): void {
    resolveViewArea(this.view, this.cssWidth, this.cssHeight, bottomLeft, viewSize);
    this.sdf.setViewArea(bottomLeft, viewSize);
    this.invalidate();
  }

  /**
   * The texture mode's target (linear half-float, drawing-buffer size), created on first use.
   * Linear because three-sdf2d encodes sRGB itself for sRGB targets while WebGL2 also encodes on
   * write to them (double encoding, reported to three-sdf2d). As `scene.background` it is converted
   * to the output colour space; three tone-maps linear backgrounds, so use `<Canvas flat>` for the
   * exact SDF colours.
   */
  get texture(): WebGLRenderTarget['texture'] {
    return this.ensureTarget().texture;
  }

  private ensureTarget(): WebGLRenderTarget {
    const width = Math.max(1, Math.round(this.cssWidth * this.pixelRatio));
    const height = Math.max(1, Math.round(this.cssHeight * this.pixelRatio));
    if (!this.target) {
      this.target = new WebGLRenderTarget(width, height, {
        type: HalfFloatType,
        colorSpace: LinearSRGBColorSpace,
        depthBuffer: false,
      });
      this.target.texture.name = 'react-sdf2d.layer';
    } else if (this.target.width !== width || this.target.height !== height) {
      this.target.setSize(width, height);
    }
    return this.target;
  }

  /**
   * Records a rendered frame for the clock and the autoscaler. `continuous` is false when the host
   * only renders on demand, so idle gaps are not mistaken for slow frames.
   */
  recordFrame(nowMs: number, continuous: boolean): void {
    this.clock.tick(nowMs, continuous);
  }

  /** Draws the SDF scene into the canvas (honouring the renderer's viewport). */
  renderToScreen(): void {
    // A translucent background blends over the canvas: clear it, or old frames would accumulate.
    if (!this.disposed && !this.contextLoss.lost && this.sdf.settings.backgroundOpacity < 1) {
      this.gl.setRenderTarget(null);
      this.gl.clear();
    }
    this.draw(null);
  }

  /** Draws the SDF scene into {@link texture}. */
  renderToTexture(): void {
    this.draw(this.ensureTarget());
  }

  private draw(output: WebGLRenderTarget | null): void {
    if (this.disposed) return;
    this.followGi();
    this.contextLoss.guard(() => {
      if (this.motionBlur > 0) {
        this.blur ??= new MotionBlur(this.gl);
        this.blur.amount = this.motionBlur;
        this.blur.render((target) => this.sdf.render(target), output);
      } else {
        this.sdf.render(output);
      }
    });
  }

  /**
   * GI switched on or off since the ladder was built (a settings toggle): the autoscaler gets the
   * ladder it would have had at creation, at the level nearest the current distance scale, so the
   * cascade resolution is one of its levers whenever GI is on.
   */
  private followGi(): void {
    const gi = this.sdf.settings.globalIllumination;
    if (!this.autoscaler || this.ladderGi === null || this.ladderGi === gi) return;
    this.ladderGi = gi;
    const current = this.autoscaler.scales.distanceScale;
    const { ladder } = giLadder(this.sdf) ?? createQualityLadder();
    let level = 0;
    for (let i = 1; i < ladder.length; i++) {
      const d = (ladder[i] as QualityScales).distanceScale;
      if (Math.abs(d - current) < Math.abs((ladder[level] as QualityScales).distanceScale - current))
        level = i;
    }
    this.autoscaler.setLadder(ladder, level);
  }

  /**
   * Draws the three.js scene over what is in the canvas (the SDF image): colour is kept, depth is
   * cleared, so meshes sit on top of the 2D layer. `scene.background` would hide it and is skipped.
   */
  renderSceneOver(scene: Scene, camera: Camera): void {
    if (this.disposed || this.contextLoss.lost) return;
    const gl = this.gl;
    const autoClear = gl.autoClear;
    const background = scene.background;
    gl.autoClear = false;
    scene.background = null;
    gl.clearDepth();
    gl.render(scene, camera);
    scene.background = background;
    gl.autoClear = autoClear;
  }

  /** Frames an orthographic camera on the view area (see {@link frameOrthographic}). */
  frameCamera(camera: Camera): void {
    frameOrthographic(camera, this.sdf.view.bottomLeft, this.sdf.view.size);
  }

  /** Frees the SDF renderer and the texture target; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.sdf.removeEventListener('compiled', this.onCompiled);
    this.contextLoss.removeEventListener('restored', this.onCompiled);
    this.contextLoss.dispose();
    this.insights.dispose();
    this.blur?.dispose();
    this.blur = null;
    this.sdf.dispose();
    this.target?.dispose();
    this.target = null;
  }
}

/**
 * With GI on at creation the autoscaler's levels also scale the cascade resolution (probe
 * spacing from the settings' value at the start level, up to 4× coarser at the cheapest).
 */
function giLadder(sdf: SdfRenderer): { ladder: QualityLadder; startLevel: number } | null {
  const s = sdf.settings;
  if (!s.globalIllumination) return null;
  const start = s.giProbeSpacing;
  const { ladder, startLevel } = createQualityLadder({
    giProbeSpacing: { start, min: Math.min(1, start), max: 4 * start },
  });
  return { ladder, startLevel };
}
