import { MINIMAP_UNIT, type MinimapMessage, ownerOf, type World } from '@decla-red/game-core';
import { cssRgb, NEUTRAL_RGB, TEAM_CSS } from '../world/palette.js';

/** What one minimap drawing needs. */
export interface MinimapInput {
  /** This round's world (planets from the seed), or null before the first patch. */
  world: World | null;
  /** Latest owners and allies from the server, or null before the first message. */
  data: MinimapMessage | null;
  /** Where you are (predicted), or null while dead and no body is drawn. */
  self: { x: number; y: number } | null;
  team: number;
  /** The part of the world the main view shows. */
  view: { x: number; y: number; width: number; height: number };
}

/** Minimum planet dot radius in CSS pixels, so small planets stay visible on a phone. */
const MIN_PLANET_PX = 2;

/**
 * Draws the minimap on a small canvas: the world disc, every planet in its owner's colour,
 * allies as dots, you as a ringed dot and the main view as a frame. Planet shapes come from the
 * seed; only owners and ally positions travel (see `MinimapMessage`).
 */
export class MinimapView {
  private readonly ctx: CanvasRenderingContext2D | null;

  constructor(private readonly canvas: HTMLCanvasElement) {
    this.ctx = canvas.getContext('2d');
  }

  draw(input: MinimapInput): void {
    const { ctx, canvas } = this;
    if (!ctx) return;
    const css = canvas.clientWidth || canvas.width;
    const dpr = typeof window === 'undefined' ? 1 : Math.min(2, window.devicePixelRatio || 1);
    const px = Math.max(1, Math.round(css * dpr));
    if (canvas.width !== px) {
      canvas.width = px;
      canvas.height = px;
    }
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, px, px);
    const world = input.world;
    if (!world) return;
    // Fit the generation disc and every planet (the first one can be bigger than a tiny world).
    let reach = world.size;
    for (const p of world.planets) reach = Math.max(reach, Math.hypot(p.x, p.y) + p.boundRadius);
    reach *= 1.05;
    const k = px / 2 / reach;
    const toX = (x: number) => px / 2 + x * k;
    const toY = (y: number) => px / 2 - y * k;
    ctx.fillStyle = 'rgba(0, 0, 0, 0.35)';
    ctx.beginPath();
    ctx.arc(px / 2, px / 2, px / 2, 0, Math.PI * 2);
    ctx.fill();
    const owners = input.data?.owners;
    for (const planet of world.planets) {
      const owner = owners?.[planet.id] ?? ownerOf(planet.ownership);
      ctx.fillStyle = owner === 0 || owner === 1 ? TEAM_CSS[owner] : cssRgb(NEUTRAL_RGB);
      ctx.beginPath();
      ctx.arc(toX(planet.x), toY(planet.y), Math.max(MIN_PLANET_PX * dpr, planet.radius * k), 0, Math.PI * 2);
      ctx.fill();
    }
    const v = input.view;
    ctx.strokeStyle = 'rgba(255, 255, 255, 0.45)';
    ctx.lineWidth = dpr;
    ctx.strokeRect(toX(v.x - v.width / 2), toY(v.y + v.height / 2), v.width * k, v.height * k);
    const allies = input.data?.allies ?? [];
    ctx.fillStyle = input.team === 1 ? '#ffb0ab' : '#a9c6f0';
    for (let i = 0; i + 1 < allies.length; i += 2) {
      ctx.beginPath();
      ctx.arc(
        toX((allies[i] ?? 0) * MINIMAP_UNIT),
        toY((allies[i + 1] ?? 0) * MINIMAP_UNIT),
        2 * dpr,
        0,
        Math.PI * 2,
      );
      ctx.fill();
    }
    if (input.self) {
      ctx.fillStyle = '#fff';
      ctx.strokeStyle = '#000';
      ctx.lineWidth = 1.5 * dpr;
      ctx.beginPath();
      ctx.arc(toX(input.self.x), toY(input.self.y), 3.5 * dpr, 0, Math.PI * 2);
      ctx.fill();
      ctx.stroke();
    }
  }
}
