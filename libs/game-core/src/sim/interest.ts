import {
  FAIR_VIEW_AREA,
  FAIR_VIEW_MAX_ASPECT,
  type Team,
  VIEW_MARGIN,
  VIEW_MAX_CHARACTERS,
  VIEW_MAX_DIRECTIONS_PER_TEAM,
  VIEW_MAX_PROJECTILES,
} from '../rules/constants.js';
import type { CharacterView } from './character.js';
import type { ProjectileView } from './projectile.js';
import type { Lamp, Planet, World } from './world.js';

/** What interest reads (a `Simulation` is one); tests and tools pass their own. */
export interface InterestSource {
  readonly world: Pick<World, 'planetIndex' | 'lampIndex'>;
  readonly characters: readonly CharacterView[];
  readonly projectiles: readonly ProjectileView[];
}

/** A view rectangle: centre and size in world units. */
export interface ViewRect {
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

/** Direction from the view centre to a living character outside the view (for edge arrows). */
export interface OffscreenCharacter {
  readonly id: string;
  readonly team: Team;
  /** Unit vector. */
  readonly dx: number;
  readonly dy: number;
  readonly distance: number;
}

/** Everything a client with a given view should know about. */
export interface InterestView {
  readonly planets: readonly Planet[];
  readonly lamps: readonly Lamp[];
  readonly characters: readonly CharacterView[];
  readonly projectiles: readonly ProjectileView[];
  readonly offscreen: readonly OffscreenCharacter[];
}

/** Circles of a character stay within this of its frame origin. */
const CHARACTER_REACH = 200;
/** Lamps light the scene up to this far beyond the view (sdf-2d's lightCutoffDistance default). */
const LAMP_REACH = 400;

/**
 * The fair view size for a display aspect ratio (width / height): area 1920×1080×4 world units²,
 * aspect clamped to [1/3, 3] so no window shape sees much further than others.
 */
export function fairViewSize(aspect: number): { width: number; height: number } {
  const a = Number.isFinite(aspect) && aspect > 0 ? aspect : 16 / 9;
  const clamped = Math.min(FAIR_VIEW_MAX_ASPECT, Math.max(1 / FAIR_VIEW_MAX_ASPECT, a));
  const height = Math.sqrt(FAIR_VIEW_AREA / clamped);
  return { width: height * clamped, height };
}

/**
 * Whom a player's view centres on: their own character, or while they are dead their living
 * killer (the kill cam, until respawn). Server interest and the client camera use the same rule.
 */
export function viewFocus(
  sim: { character(id: string): CharacterView | undefined },
  id: string,
): CharacterView | undefined {
  const self = sim.character(id);
  if (!self || self.alive || self.killerId === null) return self;
  const killer = sim.character(self.killerId);
  return killer?.alive ? killer : self;
}

/** Bounds a client-provided view to the fair view (same centre; each side at most the fair one). */
export function clampViewArea(rect: ViewRect): ViewRect {
  const w = Number.isFinite(rect.width) && rect.width > 0 ? rect.width : 0;
  const h = Number.isFinite(rect.height) && rect.height > 0 ? rect.height : 0;
  const fair = fairViewSize(h > 0 ? w / h : 16 / 9);
  return { x: rect.x, y: rect.y, width: Math.min(w, fair.width), height: Math.min(h, fair.height) };
}

/** How far one view reaches and how much it holds of each kind (the nearest to its centre win). */
export interface ViewCaps {
  /** The view rectangle grows by this factor ({@link VIEW_MARGIN}). */
  readonly margin: number;
  readonly characters: number;
  readonly projectiles: number;
  /** Off-screen characters per team (edge arrows). */
  readonly directionsPerTeam: number;
}

/** The rules' caps: {@link VIEW_MARGIN}, {@link VIEW_MAX_CHARACTERS}, {@link VIEW_MAX_PROJECTILES}, {@link VIEW_MAX_DIRECTIONS_PER_TEAM}. */
export const VIEW_CAPS: ViewCaps = {
  margin: VIEW_MARGIN,
  characters: VIEW_MAX_CHARACTERS,
  projectiles: VIEW_MAX_PROJECTILES,
  directionsPerTeam: VIEW_MAX_DIRECTIONS_PER_TEAM,
};

/**
 * Entities intersecting `rect` grown × {@link VIEW_MARGIN} (planets through the spatial index, lamps
 * with their light reach), plus directions to living characters outside it; at most `caps` of each.
 */
export function viewFor(sim: InterestSource, rect: ViewRect, caps: ViewCaps = VIEW_CAPS): InterestView {
  const hw = (rect.width * caps.margin) / 2;
  const hh = (rect.height * caps.margin) / 2;
  const minX = rect.x - hw;
  const maxX = rect.x + hw;
  const minY = rect.y - hh;
  const maxY = rect.y + hh;
  const planets = sim.world.planetIndex
    .query(minX, minY, maxX, maxY, [])
    .filter((p) => p.bbox.minX <= maxX && p.bbox.maxX >= minX && p.bbox.minY <= maxY && p.bbox.maxY >= minY);
  const lamps = sim.world.lampIndex.query(
    minX - LAMP_REACH,
    minY - LAMP_REACH,
    maxX + LAMP_REACH,
    maxY + LAMP_REACH,
    [],
  );
  const characters: CharacterView[] = [];
  const offscreen: OffscreenCharacter[] = [];
  for (const ch of sim.characters) {
    if (!ch.alive) continue;
    const r = CHARACTER_REACH;
    if (ch.x + r >= minX && ch.x - r <= maxX && ch.y + r >= minY && ch.y - r <= maxY) {
      characters.push(ch);
    } else {
      const dx = ch.x - rect.x;
      const dy = ch.y - rect.y;
      const distance = Math.hypot(dx, dy);
      offscreen.push({ id: ch.id, team: ch.team, dx: dx / distance, dy: dy / distance, distance });
    }
  }
  const projectiles = sim.projectiles.filter(
    (p) => p.x + p.r >= minX && p.x - p.r <= maxX && p.y + p.r >= minY && p.y - p.r <= maxY,
  );
  return {
    planets,
    lamps,
    characters: nearest(characters, rect, caps.characters),
    projectiles: nearest(projectiles, rect, caps.projectiles),
    offscreen: nearestPerTeam(offscreen, caps.directionsPerTeam),
  };
}

/** The `max` items nearest to the rectangle's centre (all of them, unsorted, when few enough). */
function nearest<T extends { x: number; y: number }>(items: T[], rect: ViewRect, max: number): T[] {
  if (items.length <= max) return items;
  const d = (p: T) => (p.x - rect.x) ** 2 + (p.y - rect.y) ** 2;
  return items.sort((a, b) => d(a) - d(b)).slice(0, max);
}

/** The `max` nearest off-screen characters of each team. */
function nearestPerTeam(items: OffscreenCharacter[], max: number): OffscreenCharacter[] {
  if (items.length <= max) return items;
  items.sort((a, b) => a.distance - b.distance);
  const kept = [0, 0];
  return items.filter((o) => {
    kept[o.team] = (kept[o.team] ?? 0) + 1;
    return (kept[o.team] ?? 0) <= max;
  });
}
