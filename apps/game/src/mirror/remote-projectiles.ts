import {
  type CombatState,
  PHYSICS_HZ,
  PoseHistory,
  PROJECTILE_RADIUS,
  Projectile,
  stepProjectiles,
  type World,
} from '@decla-red/game-core';
import type { ProjectileFrame } from '../frame/frame.js';

/*
 * Other players' projectiles, flown on the client. The server writes a projectile's position only
 * a few times a second (and on bounces, when its velocity changes), so drawing the schema's values
 * would show it standing still between refreshes. Each one is instead flown here with game-core's
 * own projectile step (planet bounces, fading strength) in this round's world, tick by tick, up to
 * the tick the remote characters are drawn at (the snapshot buffer's `tickAt`). A refresh the drawn
 * tick has reached replaces the local copy, flown on to that tick; the difference fades out of the
 * drawn position, so the correction never shows as a jump. Every position comes with the tick it
 * is of (the schema's `at`), so one entering the view arrives where it is now, not where it was at
 * its last refresh; and it is drawn until the patch that no longer has it.
 */

/** The schema fields of a projectile this reads (structural, so tests need no Colyseus). */
export interface RemoteProjectileEntry {
  readonly team: number;
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
  readonly strength: number;
  /** Server tick (mod 65 536) the position is of; omitted: the patch's own tick. */
  readonly at?: number;
}

/** The full tick of a position stamped `at` (mod 65 536) in a patch of tick `tick`. */
function stampedTick(tick: number, at: number | undefined): number {
  return at === undefined ? tick : tick - ((tick - at) & 0xffff);
}

interface Refresh extends RemoteProjectileEntry {
  readonly tick: number;
}

interface Tracked {
  readonly projectile: Projectile;
  /** Server tick the local copy is at (stepped up to). */
  tick: number;
  team: number;
  /** Refreshes the drawn tick has not reached yet, oldest first. */
  readonly pending: Refresh[];
  /** Last values the server sent (a change is a refresh). */
  last: RemoteProjectileEntry;
  /**
   * Tick from which it is not drawn: the tick of the first patch that lacks it (the server
   * removed it by then), so it lives on screen until the server removes it.
   */
  goneTick: number;
  offsetX: number;
  offsetY: number;
}

/** Time constant of the drawn offset's decay, ms. */
const SMOOTHING_MS = 80;
/** A correction longer than this is not blended (the two disagreed on a bounce): it snaps. */
const SNAP = 400;
/** Longest catch-up flown in one frame (2 s of ticks); a copy further behind jumps ahead. */
const MAX_CATCH_UP = 2 * PHYSICS_HZ;

const sameValues = (a: RemoteProjectileEntry, b: RemoteProjectileEntry) =>
  a.x === b.x &&
  a.y === b.y &&
  a.vx === b.vx &&
  a.vy === b.vy &&
  a.strength === b.strength &&
  a.team === b.team;

export class RemoteProjectiles {
  private readonly tracked = new Map<string, Tracked>();
  private readonly one: Projectile[] = [];
  private readonly ctx: CombatState;
  private readonly dt: number;
  private viewTick = Number.NaN;
  /** Largest correction applied at a refresh (world units), for diagnostics and tests. */
  lastError = 0;

  constructor(world: World, stepHz = PHYSICS_HZ) {
    this.dt = 1 / stepHz;
    // Only the projectile step is used: no characters, so nothing is hit here (the server says).
    this.ctx = {
      world,
      characters: [],
      byId: new Map(),
      projectiles: this.one,
      scores: [0, 0],
      tick: 0,
      options: { respawnSeconds: 0 },
      history: new PoseHistory(1),
      nextProjectileId: 0,
      emit: () => {},
    };
  }

  /** Projectiles tracked (drawn or waiting for the drawn tick). */
  get size(): number {
    return this.tracked.size;
  }

  /** Takes a patch of state tick `tick`: new projectiles, refreshes, and those the server removed. */
  onPatch(tick: number, entries: Iterable<readonly [string, RemoteProjectileEntry]>): void {
    const seen = new Set<string>();
    for (const [id, e] of entries) {
      seen.add(id);
      const t = this.tracked.get(id);
      const values = { team: e.team, x: e.x, y: e.y, vx: e.vx, vy: e.vy, strength: e.strength };
      if (!t) {
        const p = new Projectile(
          0,
          '',
          e.team === 1 ? 1 : 0,
          e.x,
          e.y,
          e.vx,
          e.vy,
          PROJECTILE_RADIUS,
          e.strength,
        );
        // Its position may be older than the patch (refreshed a few times a second): fly it on
        // from the tick it is of, so it enters with its current position.
        this.tracked.set(id, {
          projectile: p,
          tick: stampedTick(tick, e.at),
          team: e.team,
          pending: [],
          last: values,
          goneTick: Number.POSITIVE_INFINITY,
          offsetX: 0,
          offsetY: 0,
        });
        continue;
      }
      t.goneTick = Number.POSITIVE_INFINITY;
      if (!sameValues(t.last, values)) {
        t.last = values;
        t.pending.push({ ...values, tick: stampedTick(tick, e.at) });
      }
    }
    for (const [id, t] of this.tracked) if (!seen.has(id)) t.goneTick = Math.min(t.goneTick, tick);
  }

  /**
   * Flies every projectile up to `viewTick` (fractional, the drawn server tick), applying the
   * refreshes it reached and fading the drawn offsets over `dtMs` of real time.
   */
  advance(viewTick: number, dtMs: number): void {
    if (!Number.isFinite(viewTick)) return;
    this.viewTick = viewTick;
    const target = Math.floor(viewTick);
    const fade = Math.exp(-Math.max(0, dtMs) / SMOOTHING_MS);
    for (const [id, t] of this.tracked) {
      if (viewTick > t.goneTick) {
        this.tracked.delete(id);
        continue;
      }
      t.offsetX *= fade;
      t.offsetY *= fade;
      let refresh: Refresh | undefined;
      while ((t.pending[0]?.tick ?? Number.POSITIVE_INFINITY) <= target) refresh = t.pending.shift();
      if (refresh) this.applyRefresh(t, refresh, target);
      else this.fly(t, target);
    }
  }

  /** Appends the projectiles to draw at the drawn tick, leaving out those in `skip` (own shots). */
  draw(out: ProjectileFrame[], skip?: ReadonlySet<string>): void {
    const tick = this.viewTick;
    for (const [id, t] of this.tracked) {
      const p = t.projectile;
      // Not yet at the drawn tick (it appeared in a newer patch), or flown out locally.
      if (!p.alive || skip?.has(id) || !(t.tick <= tick)) continue;
      const ahead = Math.min(1, tick - t.tick) * this.dt;
      out.push({
        id,
        team: t.team,
        x: p.x + p.vx * ahead + t.offsetX,
        y: p.y + p.vy * ahead + t.offsetY,
        strength: p.strength,
      });
    }
  }

  /** Forgets everything (new round, reconnection). */
  clear(): void {
    this.tracked.clear();
    this.viewTick = Number.NaN;
  }

  private applyRefresh(t: Tracked, r: Refresh, target: number): void {
    const p = t.projectile;
    this.fly(t, target);
    const wasAlive = p.alive && t.tick === target;
    const oldX = p.x;
    const oldY = p.y;
    p.x = r.x;
    p.y = r.y;
    p.vx = r.vx;
    p.vy = r.vy;
    p.strength = r.strength;
    p.bounces = 0;
    p.alive = true;
    p.queryX = Number.POSITIVE_INFINITY;
    t.team = r.team;
    t.tick = r.tick;
    this.fly(t, target);
    if (!wasAlive || !p.alive) return;
    const ex = oldX - p.x;
    const ey = oldY - p.y;
    this.lastError = Math.hypot(ex, ey);
    if (this.lastError > SNAP) return;
    // Drawn where it was; the difference fades.
    t.offsetX += ex;
    t.offsetY += ey;
  }

  /** Steps the local copy with game-core's projectile rules up to `target`. */
  private fly(t: Tracked, target: number): void {
    if (target - t.tick > MAX_CATCH_UP) t.tick = target - MAX_CATCH_UP;
    const p = t.projectile;
    while (t.tick < target && p.alive) {
      this.one.length = 0;
      this.one.push(p);
      stepProjectiles(this.ctx, this.dt);
      t.tick++;
    }
    if (!p.alive) t.tick = Math.max(t.tick, target);
  }
}
