import type { Schema } from '@colyseus/schema';
import type { GameState, InterestView, ProjectileView, ViewRect } from '@decla-red/game-core';

/**
 * True when a projectile is worth sending to the client of `rect`: it is on the screen itself, or
 * in the view margin and flying towards the screen. Projectiles fly straight (they turn only on a
 * bounce, and then become due again if they head back), so one in the margin that moves away can
 * never be seen: sending it (about 40 bytes per viewer, plus its refreshes) only spent bytes.
 * A projectile already sent stays until it leaves the margin, so it never blinks out mid-flight.
 */
export function projectileWanted(rect: ViewRect, p: ProjectileView, alreadySent: boolean): boolean {
  if (alreadySent) return true;
  const dx = p.x - rect.x;
  const dy = p.y - rect.y;
  const hw = rect.width / 2 + p.r;
  const hh = rect.height / 2 + p.r;
  // Outside on an axis and moving further out on it: it never crosses the screen.
  if (dx > hw && p.vx >= 0) return false;
  if (dx < -hw && p.vx <= 0) return false;
  if (dy > hh && p.vy >= 0) return false;
  if (dy < -hh && p.vy <= 0) return false;
  return true;
}

/**
 * The schema entities one client should see: what the simulation's `viewFor` found near its view
 * (projectiles only when {@link projectileWanted}), plus its own character (alive or not) and its
 * private `self` entry. `sent` says which entities the client has now (to keep them steady).
 */
export function visibleEntities(
  state: GameState,
  seen: InterestView,
  selfId: string,
  rect?: ViewRect,
  sent?: (entity: Schema) => boolean,
): Set<Schema> {
  const { characters, projectiles, planets, lamps } = state;
  const next = new Set<Schema>();
  const add = (entry: Schema | undefined) => {
    if (entry) next.add(entry);
  };
  add(characters.get(selfId));
  add(state.self.get(selfId));
  for (const c of seen.characters) add(characters.get(c.id));
  for (const p of seen.projectiles) {
    const entry = projectiles.get(String(p.id));
    if (!entry) continue;
    if (rect === undefined || projectileWanted(rect, p, sent?.(entry) ?? false)) next.add(entry);
  }
  for (const p of seen.planets) add(planets.get(String(p.id)));
  for (const l of seen.lamps) add(lamps.get(String(l.id)));
  return next;
}
