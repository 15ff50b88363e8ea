import {
  HalfFloatType,
  LinearFilter,
  LinearMipmapLinearFilter,
  NearestFilter,
  type Texture,
  Vector2,
  type WebGLRenderer,
  WebGLRenderTarget,
} from 'three';
import type { FieldTextures, GiLight, LightSums, Writable } from '../frame.js';
import { type CascadeLayout, cascadeLayout } from '../gi/layout.js';
import { compileMaterials } from '../materials/compile.js';
import { FillMaterial } from '../materials/fill-material.js';
import { CascadeMaterial, GatherMaterial } from '../materials/gi-materials.js';
import { halfFloatTarget } from '../textures/half-float-target.js';
import { FullScreenPass } from './full-screen-pass.js';

/** The gather's mipmapped half-float target (see shaders/fill-glsl.ts); its owner sizes it. */
function outsideLightTarget(): WebGLRenderTarget {
  const t = new WebGLRenderTarget(1, 1, {
    depthBuffer: false,
    type: HalfFloatType,
    minFilter: LinearMipmapLinearFilter,
    magFilter: LinearFilter,
    generateMipmaps: true,
  });
  t.texture.name = 'three-sdf2d.gi.outside';
  return t;
}

/** Settings the GI pass reads each frame (a subset of SdfSettings). */
export interface GiSettings {
  readonly giProbeSpacing: number;
  readonly giBounce: number;
  readonly giLightInjection: number;
  readonly giBilinearFix: boolean;
  readonly giSteps: number;
  readonly giTemporal: number;
}

/** One frame's input of {@link GiPass.render}. */
export interface GiFrame {
  /** The field, built with its emission attachment. */
  readonly field: FieldTextures;
  /** The light pass's sums (its shadowed sum is injected into the cascades). */
  readonly lightSums: LightSums;
  readonly outputWidth: number;
  /** World position of the view's bottom-left corner (a moved view drops the temporal history). */
  readonly viewOrigin: Vector2;
  readonly settings: GiSettings & { readonly giIntensity: number };
}

/** Called around each cascade's draw (GPU timers hook here), from the top cascade (`count − 1`) down. */
export type CascadeListener = (cascade: number, count: number, phase: 'begin' | 'end') => void;

/**
 * Global illumination by radiance cascades over the memoised field (gi/layout.ts explains the
 * layout): the cascades are marched and merged from the top one down into two ping-pong
 * half-float targets, then gathered into the GI light texture the shading adds to the direct
 * light (probes inside objects filled from the light around them, shaders/fill-glsl.ts, materials/fill-material.ts). The gathered light also feeds the next frame's cascades (one bounce per frame). Nothing
 * here depends on the number of emitters: they are texels of the field's emission attachment.
 */
export class GiPass extends FullScreenPass {
  /** Layout of the last frame (null before the first). */
  layout: CascadeLayout | null = null;
  /** Hooks around each cascade draw (see {@link CascadeListener}). */
  onCascade: CascadeListener | null = null;
  private readonly cascades = [
    halfFloatTarget('three-sdf2d.gi.cascadeA', NearestFilter),
    halfFloatTarget('three-sdf2d.gi.cascadeB', NearestFilter),
  ];
  /** The gather's outside light, mipmapped for the fill of the probes inside objects. */
  private readonly outside = outsideLightTarget();
  /**
   * The gathered GI light, this frame's and last frame's (ping-pong): read by the shading and, next
   * frame, by the cascades (bounce) and the temporal blend.
   */
  private readonly gathered = [
    halfFloatTarget('three-sdf2d.gi.lightA', LinearFilter),
    halfFloatTarget('three-sdf2d.gi.lightB', LinearFilter),
  ];
  /** Index of the last frame's gathered light. */
  private current = 0;
  /** Last frame's view (origin, size) and grid, or NaN before the first: the history's frame. */
  private readonly historyView = [Number.NaN, Number.NaN, Number.NaN, Number.NaN, Number.NaN];
  private readonly cascade = new CascadeMaterial();
  private readonly gather = new GatherMaterial();
  private readonly fill = new FillMaterial();
  private readonly lightUvScale = new Vector2();
  private readonly lightUvClamp = new Vector2();

  constructor() {
    super('three-sdf2d.gi');
  }

  /** A record for {@link render}'s output. */
  createOutput(): Writable<GiLight> {
    return { texture: this.gathered[0]!.texture as Texture, uvScale: new Vector2(), intensity: 1 };
  }

  /** Compiles the cascade and gather programs. */
  compile(renderer: WebGLRenderer): Promise<unknown> {
    return compileMaterials(renderer, [this.cascade, this.gather, this.fill], this.gathered[0]!);
  }

  /** Runs every cascade and the gather; `output` receives the GI light for the shading. */
  render(renderer: WebGLRenderer, frame: GiFrame, output: Writable<GiLight>): void {
    const s = frame.settings;
    const emission = frame.field.emission;
    if (!emission) throw new Error('three-sdf2d: GI needs a field built with its emission attachment');
    const f = frame.field;
    const layout = cascadeLayout(f.viewSize.x, f.viewSize.y, frame.outputWidth, s.giProbeSpacing);
    this.resize(renderer, layout);
    this.layout = layout;
    const history = this.gathered[this.current]!;
    const gathered = this.gathered[1 - this.current]!;
    this.current = 1 - this.current;
    const same = this.sameView(frame.viewOrigin, f.viewSize, layout);
    this.begin();
    const sums = frame.lightSums;
    this.lightUvScale.set(sums.used.x / sums.size.x, sums.used.y / sums.size.y);
    this.lightUvClamp.set((sums.used.x - 0.5) / sums.size.x, (sums.used.y - 0.5) / sums.size.y);
    const c = this.cascade;
    c.steps = s.giSteps;
    c.bilinearFix = s.giBilinearFix;
    c.setFrame(f, layout, {
      color: f.color,
      emission,
      previous: history.texture,
      light: sums.shadowed,
      lightUvScale: this.lightUvScale,
      lightUvClamp: this.lightUvClamp,
      bounce: Math.min(1, s.giBounce),
      // Nothing to inject: the cascades skip the read.
      injection: sums.empty ? 0 : s.giLightInjection,
    });
    for (let i = layout.count - 1; i >= 0; i--) {
      const target = this.cascades[i % 2]!;
      const upper = i + 1 < layout.count ? this.cascades[(i + 1) % 2]!.texture : null;
      c.setCascade(i, upper);
      this.onCascade?.(i, layout.count, 'begin');
      renderer.setRenderTarget(target);
      this.draw(renderer, c);
      this.onCascade?.(i, layout.count, 'end');
    }
    this.gather.setFrame(f, layout, this.cascades[0]!.texture);
    renderer.setRenderTarget(this.outside);
    this.draw(renderer, this.gather); // three builds its mipmaps after the draw
    // Temporal accumulation only over the same view: a moved view's history lies elsewhere.
    const temporal = same ? Math.min(0.95, Math.max(0, s.giTemporal || 0)) : 0;
    this.fill.setFrame(f, layout, this.outside.texture, history.texture, temporal);
    renderer.setRenderTarget(gathered);
    this.draw(renderer, this.fill);
    output.texture = gathered.texture;
    // vUv × viewSize / spacing0 = continuous probe coordinates; ÷ probes = uv.
    output.uvScale.set(
      f.viewSize.x / (layout.spacing0 * layout.probesX),
      f.viewSize.y / (layout.spacing0 * layout.probesY),
    );
    output.intensity = s.giIntensity;
  }

  /** True when the view and grid are last frame's; remembers this frame's. */
  private sameView(origin: Vector2, size: Vector2, layout: CascadeLayout): boolean {
    const now = [origin.x, origin.y, size.x, size.y, layout.spacing0];
    const same = now.every((v, i) => v === this.historyView[i]);
    for (let i = 0; i < now.length; i++) this.historyView[i] = now[i]!;
    return same;
  }

  /** Sizes every target to the probe grid; a new grid starts without bounce light or history. */
  private resize(renderer: WebGLRenderer, layout: CascadeLayout): void {
    const t = this.gathered[0]!;
    if (t.width === layout.probesX && t.height === layout.probesY) return;
    for (const target of [...this.cascades, this.outside, ...this.gathered])
      target.setSize(layout.probesX, layout.probesY);
    this.historyView.fill(Number.NaN);
    for (const g of this.gathered) {
      renderer.setRenderTarget(g);
      this.clear(renderer, 0x000000, 0);
    }
  }

  override dispose(): void {
    super.dispose();
    for (const t of this.cascades) t.dispose();
    for (const g of this.gathered) g.dispose();
    this.outside.dispose();
    this.cascade.dispose();
    this.gather.dispose();
    this.fill.dispose();
  }
}
