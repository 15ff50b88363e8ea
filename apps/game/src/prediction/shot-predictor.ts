import type { Projectile, ShotEvent, SimEvent } from '@decla-red/game-core';
import type { ProjectileFrame } from '../frame/frame.js';
import { EnergyReconciler } from './energy-reconciler.js';
import type { DrawnOffset, OwnShot, ServerProjectile, ShotSource } from './shot-types.js';

export type { DrawnOffset, ServerProjectile, ShotSource } from './shot-types.js';

/*
 * Predicted own shots. The own character fires in the client's private game-core simulation
 * (core-stepper.ts) the moment the trigger allows it, so the shot is drawn (and heard) in that
 * frame; its client id (the event's `shotId`) goes out with the next input frame (`InputFrame.shot`). The server's `shot`
 * event echoes the id with its projectile id and fire tick: from then on every authoritative
 * sample of that projectile (position, velocity at a patch tick) is compared with the local one at
 * the same age, the local projectile is moved onto the server's path and the drawn position keeps
 * a decaying offset, so the correction never shows as a jump. A shot the server refused (no event)
 * is dropped after 2 × RTT (at least 150 ms, longer while shots echo slower); one the server removed (hit, faded) goes with it.
 */

/** Errors longer than this snap the local projectile (a bounce the two disagreed on). */
const SNAP = 400;
/** Time constant of the drawn offset's decay, ms. */
const SMOOTHING_MS = 80;
/** Shortest wait for the server's `shot` event before a prediction counts as refused. */
const MIN_REFUSAL_MS = 150;
/**
 * Margin over the slowest recent echo of a matched shot. A shot's echo is slower than a ping: the
 * input waits for its 25 ms step, the server's shot interval may hold it a little (jitter bunches
 * requests), and the event rides the next 20 Hz patch. A deadline of 2 × ping alone dropped
 * shots the server did fire (2 of 44 with the trigger held at 150 ms ± 40 ms).
 */
const ECHO_MARGIN = 1.25;
/** How fast the slowest-echo estimate forgets a spike, ms per ms. */
const ECHO_DECAY = 0.05;

export class ShotPredictor {
  private readonly shots: OwnShot[] = [];
  private nextId = 1;
  private readonly energy = new EnergyReconciler();
  /** Server projectile ids drawn from the prediction (left out of the remote ones). */
  readonly claimed = new Set<string>();
  /** Predictions dropped as refused and matched to the server's, for diagnostics and tests. */
  refused = 0;
  matched = 0;
  /** Largest correction applied to a matched shot (world units). */
  lastError = 0;

  /** Slowest recent echo of a matched shot (fire to the server's event), ms, decaying. */
  private slowestEcho = 0;
  private lastUpdate = Number.NaN;
  private drawn: DrawnOffset | undefined;

  /**
   * Per frame, after the private simulation advanced: takes the shots it fired (their `shot`
   * events are returned, for sound and for the input frame) and fades and drops as {@link update}.
   * `drawn` is the own character's drawn offset (the predictor): shots leave the drawn muzzle.
   */
  step(
    now: number,
    source: ShotSource | undefined,
    selfId: string,
    team: number,
    rttMs: number,
    drawn?: DrawnOffset,
  ): ShotEvent[] {
    this.drawn = drawn;
    const fresh = source?.newShots() ?? [];
    const events = fresh.length > 0 ? this.fired(now, fresh, selfId, team, drawn?.offset) : [];
    this.update(now, Number.isNaN(this.lastUpdate) ? 0 : now - this.lastUpdate, rttMs);
    this.lastUpdate = now;
    return events;
  }

  /**
   * Takes the projectiles the own character just fired; returns their `shot` events (sound).
   * `drawnOffset` is how far the own character is drawn from its simulated body (the predictor's
   * fading correction): the shot leaves the drawn muzzle and the difference fades like it.
   */
  fired(
    now: number,
    projectiles: readonly { projectile: Projectile; tick: number }[],
    selfId: string,
    team: number,
    drawnOffset: { x: number; y: number } = { x: 0, y: 0 },
  ): ShotEvent[] {
    const events: ShotEvent[] = [];
    for (const { projectile: p, tick: localTick } of projectiles) {
      const id = this.nextId;
      this.nextId = this.nextId >= 0xffffffff ? 1 : this.nextId + 1;
      this.shots.push({
        id,
        projectile: p,
        firedAt: now,
        localTick,
        team,
        serverId: null,
        serverTick: 0,
        echoed: false,
        lastX: Number.NaN,
        lastY: Number.NaN,
        carryX: drawnOffset.x,
        carryY: drawnOffset.y,
        offsetX: 0,
        offsetY: 0,
      });
      events.push({
        type: 'shot',
        tick: 0,
        shooterId: selfId,
        projectileId: -id,
        x: p.x,
        y: p.y,
        strength: p.strength,
        shotId: id,
      });
    }
    return events;
  }

  /** Matches the server's own `shot` events; returns the events without those (already played). */
  onEvents(events: readonly SimEvent[], selfId: string): SimEvent[] {
    const out: SimEvent[] = [];
    for (const e of events) {
      if (e.type === 'shot' && e.shooterId === selfId && e.shotId !== undefined) {
        const shot = this.shots.find((s) => s.id === e.shotId);
        if (shot) {
          shot.serverId = String(e.projectileId);
          shot.serverTick = e.tick;
          this.claimed.add(shot.serverId);
          this.matched++;
          continue;
        }
      }
      out.push(e);
    }
    return out;
  }

  /**
   * Takes a patch received at `now` (state tick `tick`): corrects the matched shots ({@link
   * correct}) and reconciles the predicted energy with the server's (`self`).
   */
  onPatch(
    now: number,
    tick: number,
    source: ShotSource | undefined,
    server: { get(id: string): ServerProjectile | undefined },
    self: { readonly energy: number } | undefined,
    rttMs: number,
  ): void {
    if (!source) return;
    this.correct(tick, source.sim.tick, source.sim.dt, server);
    if (self) source.nudgeEnergy(this.energy.correction(now, source.energy, self.energy, rttMs));
  }

  /**
   * For each matched shot, a new server position (the schema refreshes positions a
   * few times a second and on bounces) at `tick` corrects the local projectile; a shot whose server
   * projectile is gone is dropped.
   */
  correct(
    tick: number,
    localTick: number,
    dt: number,
    server: { get(id: string): ServerProjectile | undefined },
  ): void {
    for (const shot of this.shots) {
      if (shot.serverId === null) continue;
      const s = server.get(shot.serverId);
      if (!s) {
        shot.projectile.alive = false;
        continue;
      }
      if (s.x === shot.lastX && s.y === shot.lastY) continue;
      shot.lastX = s.x;
      shot.lastY = s.y;
      // The server's projectile at the local one's age, along its straight flight.
      const ahead = (localTick - shot.localTick - (tick - shot.serverTick)) * dt;
      const p = shot.projectile;
      const ex = s.x + s.vx * ahead - p.x;
      const ey = s.y + s.vy * ahead - p.y;
      this.lastError = Math.hypot(ex, ey);
      p.x += ex;
      p.y += ey;
      p.vx = s.vx;
      p.vy = s.vy;
      // Drawn where it was; the difference fades (a snap fades too, only faster).
      shot.offsetX -= ex;
      shot.offsetY -= ey;
      if (this.lastError > SNAP) {
        shot.offsetX *= 0.5;
        shot.offsetY *= 0.5;
      }
    }
  }

  /** Per frame: fades the offsets, drops refused and finished shots. */
  update(now: number, dtMs: number, rttMs: number): void {
    const fade = Math.exp(-Math.max(0, dtMs) / SMOOTHING_MS);
    this.slowestEcho = Math.max(0, this.slowestEcho - ECHO_DECAY * Math.max(0, dtMs));
    for (const shot of this.shots)
      if (shot.serverId !== null && !shot.echoed) {
        shot.echoed = true;
        this.slowestEcho = Math.max(this.slowestEcho, now - shot.firedAt);
      }
    const deadline = this.refusalDeadline(rttMs);
    for (let i = this.shots.length - 1; i >= 0; i--) {
      const shot = this.shots[i] as OwnShot;
      shot.offsetX *= fade;
      shot.offsetY *= fade;
      const carry = Math.hypot(shot.carryX, shot.carryY);
      if (carry > 0) {
        const k = this.drawn ? this.drawn.fadedLength(carry, dtMs) / carry : fade;
        shot.carryX *= k;
        shot.carryY *= k;
      }
      const refused = shot.serverId === null && now - shot.firedAt > deadline;
      if (refused) this.refused++;
      if (refused || !shot.projectile.alive) {
        if (shot.serverId !== null) this.claimed.delete(shot.serverId);
        this.shots.splice(i, 1);
      }
    }
  }

  /**
   * How long a prediction waits for the server's `shot` event before it counts as refused and
   * vanishes: 2 × RTT (at least 150 ms), or longer while matched shots have echoed slower than
   * that ({@link ECHO_MARGIN} × the slowest recent echo).
   */
  refusalDeadline(rttMs: number): number {
    return Math.max(MIN_REFUSAL_MS, 2 * rttMs, ECHO_MARGIN * this.slowestEcho);
  }

  /** Appends the own shots to draw. */
  draw(out: ProjectileFrame[]): void {
    for (const s of this.shots) {
      const p = s.projectile;
      out.push({
        id: `own:${s.id}`,
        team: s.team,
        x: p.x + s.carryX + s.offsetX,
        y: p.y + s.carryY + s.offsetY,
        strength: p.strength,
      });
    }
  }

  /** Shots in flight (predicted, matched or not). */
  get size(): number {
    return this.shots.length;
  }

  /** Forgets every shot (new round, death, reconnection). */
  clear(): void {
    this.shots.length = 0;
    this.claimed.clear();
  }
}
