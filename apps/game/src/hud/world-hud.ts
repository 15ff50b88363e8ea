import { ownerOf } from '@decla-red/game-core';
import { worldToScreen } from '../frame/camera.js';
import type { FrameState } from '../frame/frame.js';
import type { PlayerEntry, PointPopup } from '../store/game-store.js';
import { TEAM_CSS } from '../world/palette.js';
import { framePoint, SafeFrameMeter } from './safe-frame.js';

/** How long a "+1" floats, ms. */
export const POPUP_MS = 1200;
const ARROW_MARGIN = 28;
/** Gap between the own character's top on screen and its tag, px. */
const SELF_TAG_GAP = 6;

/** Element pool keyed by id: creates on demand, hides what a frame did not use. */
class Pool {
  private readonly items = new Map<string, HTMLElement>();
  private used = new Set<string>();

  constructor(
    private readonly parent: HTMLElement,
    private readonly make: () => HTMLElement,
  ) {}

  get(id: string): HTMLElement {
    let el = this.items.get(id);
    if (!el) {
      el = this.make();
      this.parent.appendChild(el);
      this.items.set(id, el);
    }
    this.used.add(id);
    el.hidden = false;
    return el;
  }

  /** Removes the elements not requested since the last call. */
  finish(): void {
    for (const [id, el] of this.items) {
      if (!this.used.has(id)) {
        el.remove();
        this.items.delete(id);
      }
    }
    this.used = new Set();
  }
}

function div(className: string, ...children: HTMLElement[]): HTMLElement {
  const el = document.createElement('div');
  el.className = className;
  for (const c of children) el.appendChild(c);
  return el;
}

function setText(el: Element | null | undefined, text: string): void {
  if (el && el.textContent !== text) el.textContent = text;
}

/**
 * The HUD parts that move with the world — tags over heads, ownership rings over planets with
 * "+1" pop-ups, arrows to off-screen allies and enemies — updated imperatively every frame from
 * the frame state, so React never re-renders for them.
 */
export class WorldHud {
  private readonly tags: Pool;
  private readonly rings: Pool;
  private readonly popups: Pool;
  private readonly arrows: Pool;
  private readonly safe: SafeFrameMeter;

  constructor(root: HTMLElement) {
    this.safe = new SafeFrameMeter(root, ARROW_MARGIN);
    this.tags = new Pool(root, () =>
      div('tag', div('tag-name'), div('tag-health', div('tag-health-fill')), div('tag-score')),
    );
    this.rings = new Pool(root, () => div('planet-ring'));
    this.popups = new Pool(root, () => div('popup'));
    this.arrows = new Pool(root, () => div('arrow'));
  }

  update(
    frame: FrameState,
    width: number,
    height: number,
    players: Readonly<Record<string, PlayerEntry>>,
    popups: readonly PointPopup[],
    selfTeam: number,
  ): void {
    const view = frame.view;
    const scale = Math.max(width / view.width, height / view.height);
    for (const c of frame.characters) {
      const head = c.circles[0];
      // Above the head, along the character's up; the own tag above the character on the screen
      // instead, so it never covers it on the side or underside of a planet.
      const up = { x: -Math.sin(c.angle), y: Math.cos(c.angle) };
      const p = c.isSelf
        ? aboveOnScreen(c.circles, view, width, height, scale)
        : worldToScreen(view, width, height, head.x + up.x * 90, head.y + up.y * 90);
      if (p.x < -100 || p.y < -60 || p.x > width + 100 || p.y > height + 60) continue;
      const el = this.tags.get(c.id);
      el.style.transform = `translate(${p.x.toFixed(1)}px, ${p.y.toFixed(1)}px) translate(-50%, -100%)`;
      el.dataset['team'] = String(c.team);
      el.dataset['id'] = c.id;
      el.classList.toggle('tag-self', c.isSelf);
      const info = players[c.id];
      setText(el.children[0], info?.name ?? '');
      el.children[0]?.classList.toggle('is-bot', info?.isBot === true);
      const fill = el.children[1]?.firstElementChild as HTMLElement | null;
      if (fill) {
        const w = `${Math.max(0, Math.min(100, c.health))}%`;
        if (fill.style.width !== w) fill.style.width = w;
      }
      el.dataset['health'] = String(Math.round(c.health));
      setText(el.children[2], info ? `${info.kills}/${info.deaths}` : '');
    }
    this.tags.finish();

    const planetById = new Map(frame.planets.map((p) => [p.id, p]));
    for (const planet of frame.planets) {
      const { x, y, radius } = planet.shape;
      const p = worldToScreen(view, width, height, x, y);
      const r = radius * scale;
      if (p.x + r < 0 || p.y + r < 0 || p.x - r > width || p.y - r > height) continue;
      const el = this.rings.get(planet.id);
      // The ring sits at the planet centre; a conic gradient shows how far the leading team holds it.
      const owner = ownerOf(planet.ownership);
      const share = Math.round(Math.abs(planet.ownership - 0.5) * 200);
      const color = planet.ownership < 0.5 ? TEAM_CSS[0] : TEAM_CSS[1];
      el.style.transform = `translate(${p.x.toFixed(1)}px, ${p.y.toFixed(1)}px) translate(-50%, -50%)`;
      const bg = `conic-gradient(${color} ${share}%, rgba(255,255,255,0.15) ${share}% 100%)`;
      if (el.style.background !== bg) el.style.background = bg;
      el.dataset['owner'] = String(owner);
      el.dataset['id'] = planet.id;
      el.title = `planet ${planet.id}`;
    }
    this.rings.finish();

    for (const popup of popups) {
      const age = frame.now - popup.at;
      const planet = planetById.get(popup.planetId);
      if (!planet || age < 0 || age > POPUP_MS) continue;
      const p = worldToScreen(view, width, height, planet.shape.x, planet.shape.y);
      const el = this.popups.get(String(popup.key));
      const rise = (age / POPUP_MS) * 40;
      el.style.transform = `translate(${p.x.toFixed(1)}px, ${(p.y - 28 - rise).toFixed(1)}px) translate(-50%, -50%)`;
      el.style.opacity = String(1 - age / POPUP_MS);
      el.style.color = TEAM_CSS[popup.team === 1 ? 1 : 0];
      setText(el, '+1');
    }
    this.popups.finish();

    // Arrows run along a frame clear of the score bar, the buttons and the minimap (safe-frame.ts).
    const safe = this.safe.get(frame.now, width, height);
    const place = (kind: 'ally' | 'enemy', team: number, angles: readonly number[]) => {
      angles.forEach((angle, i) => {
        const el = this.arrows.get(`${kind}-${i}`);
        const p = framePoint(angle, width, height, safe);
        el.style.transform = `translate(${p.x.toFixed(1)}px, ${p.y.toFixed(1)}px) translate(-50%, -50%) rotate(${(-angle).toFixed(3)}rad)`;
        el.style.borderLeftColor = TEAM_CSS[team === 1 ? 1 : 0];
        el.dataset['kind'] = kind;
      });
    };
    place('ally', selfTeam, frame.allies);
    place('enemy', 1 - selfTeam, frame.enemies);
    this.arrows.finish();
  }
}

/** The point just above a character's circles on the screen (x: their middle), CSS px. */
function aboveOnScreen(
  circles: readonly { x: number; y: number; r: number }[],
  view: FrameState['view'],
  width: number,
  height: number,
  scale: number,
): { x: number; y: number } {
  let top = Number.POSITIVE_INFINITY;
  let left = Number.POSITIVE_INFINITY;
  let right = Number.NEGATIVE_INFINITY;
  for (const c of circles) {
    const p = worldToScreen(view, width, height, c.x, c.y);
    const r = c.r * scale;
    top = Math.min(top, p.y - r);
    left = Math.min(left, p.x - r);
    right = Math.max(right, p.x + r);
  }
  return { x: (left + right) / 2, y: top - SELF_TAG_GAP };
}

/** Where a ray from the screen centre at `angle` (radians, y up) meets the inset screen edge. */
export function edgePoint(
  angle: number,
  width: number,
  height: number,
  margin: number,
): { x: number; y: number } {
  const dx = Math.cos(angle);
  const dy = -Math.sin(angle);
  const hw = width / 2 - margin;
  const hh = height / 2 - margin;
  const t = Math.min(
    Math.abs(dx) > 1e-9 ? hw / Math.abs(dx) : Number.POSITIVE_INFINITY,
    Math.abs(dy) > 1e-9 ? hh / Math.abs(dy) : Number.POSITIVE_INFINITY,
  );
  return { x: width / 2 + dx * t, y: height / 2 + dy * t };
}
