import { planetOutline } from '@decla-red/game-core';
import { Color, SRGBColorSpace, Vector2, WebGLRenderer } from 'three';
import { CircleLight, type Drawable, MetaCircle, Polygon, SdfRenderer } from 'three-sdf2d';
import type { FrameState } from './frame.js';
import { ownershipColor, TEAM_RGB } from './palette.js';

/** Outline segments per planet: one GPU polygon type for all planets, close to the collision shape. */
const PLANET_SEGMENTS = 28;
/** Light reach in world units per unit of a lamp's intensity (three-sdf2d's falloff distance). */
const LAMP_REACH = 180;
/** Projectile light reach per point of strength. */
const PROJECTILE_REACH = 3;

interface CharacterShapes {
  circles: [MetaCircle, MetaCircle, MetaCircle];
  light: CircleLight;
  seen: number;
}

// three-sdf2d's Drawable is invariant in its descriptor type (a typing gap, not a runtime one).
const d = (...items: (Polygon | MetaCircle | CircleLight)[]) => items as unknown as Drawable[];

const srgb = (rgb: readonly number[], out = new Color()) =>
  out.setRGB(rgb[0]! / 255, rgb[1]! / 255, rgb[2]! / 255, SRGBColorSpace);

/**
 * The world drawn with three-sdf2d: planets as polygons of their exact collision outline tinted by
 * ownership, lamps as circle lights, characters as three smooth-unioned MetaCircles, projectiles as
 * small lights. Drawables are pooled by entity id and mutated in place every frame.
 */
export class SdfWorld {
  readonly gl: WebGLRenderer;
  readonly sdf: SdfRenderer;
  private readonly planets = new Map<string, { shape: Polygon; seen: number }>();
  private readonly lamps = new Map<string, { light: CircleLight; seen: number }>();
  private readonly characters = new Map<string, CharacterShapes>();
  private readonly projectiles = new Map<string, { light: CircleLight; seen: number }>();
  private serial = 0;
  private readonly bottomLeft = new Vector2();
  private readonly size = new Vector2();
  private readonly scratch = new Color();

  constructor(canvas: HTMLCanvasElement) {
    this.gl = new WebGLRenderer({
      canvas,
      antialias: false,
      alpha: true,
      powerPreference: 'high-performance',
    });
    this.gl.setPixelRatio(1);
    this.gl.setClearColor(0x000000, 0);
    this.sdf = new SdfRenderer(this.gl, {
      settings: {
        // The CSS gradient behind the canvas is the sky; lights brighten it through this opacity.
        backgroundColor: new Color(1, 1, 1),
        backgroundOpacity: 0.3,
        ambientLight: new Color(0.35, 0.3, 0.4),
        distanceScale: 0.5,
        lightsScale: 1,
        lightCutoffDistance: 600,
      },
    });
  }

  setSize(width: number, height: number): void {
    this.gl.setSize(width, height, false);
    this.sdf.setSize(width, height);
  }

  /** Syncs the drawables with `frame` and renders. */
  render(frame: FrameState, width: number, height: number): void {
    const serial = ++this.serial;
    const view = frame.view;
    // Cover the canvas: the fair view's shape follows the canvas except beyond the clamped aspect.
    const k = Math.max(width / view.width, height / view.height);
    this.size.set(width / k, height / k);
    this.bottomLeft.set(view.x - this.size.x / 2, view.y - this.size.y / 2);
    this.sdf.setViewArea(this.bottomLeft, this.size);

    for (const p of frame.planets) {
      let entry = this.planets.get(p.id);
      if (!entry) {
        const vertices = planetOutline(p.shape, PLANET_SEGMENTS).map((v) => new Vector2(v.x, v.y));
        entry = { shape: new Polygon(vertices), seen: serial };
        this.planets.set(p.id, entry);
        this.sdf.add(...d(entry.shape));
      }
      entry.seen = serial;
      srgb(ownershipColor(p.ownership), entry.shape.color);
    }
    for (const l of frame.lamps) {
      let entry = this.lamps.get(l.id);
      if (!entry) {
        const color = new Color(l.color);
        entry = {
          light: new CircleLight(new Vector2(l.x, l.y), color, l.intensity * LAMP_REACH),
          seen: serial,
        };
        this.lamps.set(l.id, entry);
        this.sdf.add(entry.light);
      }
      entry.seen = serial;
    }
    for (const c of frame.characters) {
      let entry = this.characters.get(c.id);
      if (!entry) {
        const color = srgb(TEAM_RGB[c.team === 1 ? 1 : 0]);
        const circles = c.circles.map(
          (circle) => new MetaCircle(new Vector2(circle.x, circle.y), circle.r, { color }),
        ) as [MetaCircle, MetaCircle, MetaCircle];
        const light = new CircleLight(new Vector2(c.x, c.y), srgb(TEAM_RGB[c.team === 1 ? 1 : 0]), 90);
        entry = { circles, light, seen: serial };
        this.characters.set(c.id, entry);
        this.sdf.add(...d(...circles, light));
      }
      entry.seen = serial;
      for (let i = 0; i < 3; i++) {
        const circle = c.circles[i]!;
        const shape = entry.circles[i]!;
        shape.center.set(circle.x, circle.y);
        shape.radius = circle.r;
      }
      // A faint team-coloured glow above the head so characters read in the dark.
      const head = c.circles[0];
      entry.light.center.set(head.x + (head.x - c.x) * 0.6, head.y + (head.y - c.y) * 0.6);
      srgb(TEAM_RGB[c.team === 1 ? 1 : 0], this.scratch);
      entry.light.color.copy(this.scratch);
    }
    for (const p of frame.projectiles) {
      let entry = this.projectiles.get(p.id);
      if (!entry) {
        const color = srgb(TEAM_RGB[p.team === 1 ? 1 : 0]).multiplyScalar(3);
        entry = { light: new CircleLight(new Vector2(p.x, p.y), color, 20), seen: serial };
        this.projectiles.set(p.id, entry);
        this.sdf.add(entry.light);
      }
      entry.seen = serial;
      entry.light.center.set(p.x, p.y);
      entry.light.intensity = 20 + p.strength * PROJECTILE_REACH;
    }
    this.sweep(serial);
    this.sdf.render();
  }

  /** Removes drawables of entities that left the frame. */
  private sweep(serial: number): void {
    for (const [id, e] of this.planets) if (e.seen !== serial) this.drop(this.planets, id, e.shape);
    for (const [id, e] of this.lamps) if (e.seen !== serial) this.drop(this.lamps, id, e.light);
    for (const [id, e] of this.projectiles) if (e.seen !== serial) this.drop(this.projectiles, id, e.light);
    for (const [id, e] of this.characters) {
      if (e.seen !== serial) {
        this.sdf.remove(...d(...e.circles, e.light));
        this.characters.delete(id);
      }
    }
  }

  private drop<T>(map: Map<string, T>, id: string, drawable: Polygon | CircleLight): void {
    this.sdf.remove(...d(drawable));
    map.delete(id);
  }

  /** Current render scales (reported to the server). */
  get scales(): { distanceScale: number; lightsScale: number } {
    return { distanceScale: this.sdf.settings.distanceScale, lightsScale: this.sdf.settings.lightsScale };
  }

  dispose(): void {
    this.sdf.dispose();
    this.gl.dispose();
  }
}
