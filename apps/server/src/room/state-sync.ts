import { Encoder } from '@colyseus/schema';
import {
  ANGLE_SCALE,
  CharacterState,
  type CharacterView,
  CIRCLE_OFFSET_UNIT,
  encodePlanetShape,
  type GameState,
  LampState,
  PlanetState,
  PlayerInfo,
  ProjectileState,
  type ProjectileView,
  type Simulation,
  VELOCITY_UNIT,
  type ViewRect,
} from '@decla-red/game-core';
import { CADENCE, type Cadence, onAnyScreen } from './cadence.js';

// A 256-player room's first full state (every PlayerInfo) outgrows schema's 8 KB default encode
// buffer; raise it once (only ever upwards, so a host's own larger setting stays).
Encoder.BUFFER_SIZE = Math.max(Encoder.BUFFER_SIZE, 64 * 1024);

const clampInt = (value: number, min: number, max: number) => Math.max(min, Math.min(max, Math.round(value)));

/** Writes one character's view into its schema; values are quantised so unchanged ones send nothing. */
export function writeCharacter(target: CharacterState, c: CharacterView): void {
  target.team = c.team;
  target.alive = c.alive;
  target.health = clampInt(c.health, 0, 255);
  target.x = c.x;
  target.y = c.y;
  target.vx = clampInt(c.vx / VELOCITY_UNIT, -128, 127);
  target.vy = clampInt(c.vy / VELOCITY_UNIT, -128, 127);
  target.angle = clampInt(wrapAngle(c.angle) * ANGLE_SCALE, -32768, 32767);
  target.respawnIn = c.alive ? 0 : clampInt(Math.ceil(c.respawnIn), 0, 255);
  // Circles in the character frame: rotate (circle − origin) by −angle.
  const cos = Math.cos(c.angle);
  const sin = Math.sin(c.angle);
  const local = (i: 0 | 1 | 2): [number, number] => {
    const circle = c.circles[i];
    const dx = circle.x - c.x;
    const dy = circle.y - c.y;
    const u = CIRCLE_OFFSET_UNIT;
    return [clampInt((dx * cos + dy * sin) / u, -128, 127), clampInt((-dx * sin + dy * cos) / u, -128, 127)];
  };
  [target.c0x, target.c0y] = local(0);
  [target.c1x, target.c1y] = local(1);
  [target.c2x, target.c2y] = local(2);
}

/** Angle in (−π, π]. */
function wrapAngle(a: number): number {
  const t = a % (2 * Math.PI);
  return t > Math.PI ? t - 2 * Math.PI : t <= -Math.PI ? t + 2 * Math.PI : t;
}

/**
 * Writes one projectile's view into its schema. Position and strength only when `refresh` is set
 * or the velocity changed (a bounce), stamped with the server `tick` they are of (`at`): in
 * between, clients fly the projectile on from there.
 */
export function writeProjectile(
  target: ProjectileState,
  p: ProjectileView,
  refresh: boolean,
  tick = 0,
): void {
  const vx = clampInt(p.vx, -32768, 32767);
  const vy = clampInt(p.vy, -32768, 32767);
  if (!refresh && vx === target.vx && vy === target.vy) return;
  target.team = p.team;
  target.x = p.x;
  target.y = p.y;
  target.vx = vx;
  target.vy = vy;
  target.strength = clampInt(p.strength, 0, 255);
  target.at = tick & 0xffff;
}

/** Projectile positions are refreshed every this many patches by default (2 Hz at 20 Hz patches). */
export const PROJECTILE_REFRESH_PATCHES = CADENCE.projectileRefresh;

/**
 * Mirrors a {@link Simulation} into a {@link GameState}: creates, updates and deletes map entries
 * so the schema holds exactly the simulation's entities. Called at the patch rate, not per step.
 */
export class StateSync {
  private worldSeed = -1;
  private worldRound = -1;
  private syncs = 0;

  constructor(
    readonly state: GameState,
    readonly sim: Simulation,
    /** Update rates (the benchmark compares others). @defaultValue {@link CADENCE} */
    readonly cadence: Cadence = CADENCE,
  ) {}

  /**
   * Brings every field up to date; returns true when a new world replaced the planets and lamps.
   * With `screens` (the clients' view rectangles, at patch time), characters on none of them are
   * written only every {@link CADENCE.offScreenCharacter} syncs (see room/cadence.ts); without,
   * every character is written (joins, leaves, tests).
   */
  sync(screens?: readonly ViewRect[]): boolean {
    this.syncs++;
    const rebuilt = this.syncWorld();
    this.syncRound();
    this.syncCharacters(screens);
    this.syncProjectiles();
    return rebuilt;
  }

  private syncWorld(): boolean {
    const { sim, state } = this;
    const world = sim.world;
    for (const planet of world.planets) {
      const entry = state.planets.get(String(planet.id));
      if (entry) entry.ownership = planet.ownership;
    }
    if (world.seed === this.worldSeed && sim.round.number === this.worldRound) return false;
    this.worldSeed = world.seed;
    this.worldRound = sim.round.number;
    state.planets.clear();
    state.lamps.clear();
    for (const planet of world.planets) {
      const entry = new PlanetState();
      entry.id = String(planet.id);
      entry.x = planet.x;
      entry.y = planet.y;
      entry.radius = planet.radius;
      entry.shape = encodePlanetShape(planet);
      entry.ownership = planet.ownership;
      state.planets.set(entry.id, entry);
    }
    for (const lamp of world.lamps) {
      const entry = new LampState();
      entry.id = String(lamp.id);
      entry.x = lamp.x;
      entry.y = lamp.y;
      entry.color = lamp.color;
      entry.intensity = lamp.intensity;
      state.lamps.set(entry.id, entry);
    }
    return true;
  }

  private syncRound(): void {
    const { round } = this.state;
    const simRound = this.sim.round;
    round.number = simRound.number;
    round.phase = simRound.phase;
    round.winner = simRound.phase === 'ended' ? simRound.winner : -1;
    round.nextRoundIn = simRound.phase === 'ended' ? clampInt(Math.ceil(simRound.endsIn), 0, 255) : 0;
    round.seed = simRound.seed >>> 0;
    round.worldSize = this.sim.world.size;
    const [decla, red] = this.sim.scores;
    round.scoreDecla = Math.floor(decla ?? 0);
    round.scoreRed = Math.floor(red ?? 0);
  }

  private syncCharacters(screens: readonly ViewRect[] | undefined): void {
    const { state } = this;
    const seen = new Set<string>();
    const farDue = this.syncs % this.cadence.offScreenCharacter === 0;
    for (const c of this.sim.characters) {
      seen.add(c.id);
      let entry = state.characters.get(c.id);
      if (!entry) {
        entry = new CharacterState();
        entry.id = c.id;
        state.characters.set(c.id, entry);
        writeCharacter(entry, c);
      } else if (!screens || farDue || onAnyScreen(screens, c.x, c.y)) {
        writeCharacter(entry, c);
      }
      let info = state.players.get(c.id);
      if (!info) {
        info = new PlayerInfo();
        info.id = c.id;
        state.players.set(c.id, info);
      }
      info.name = c.name;
      info.team = c.team;
      info.isBot = c.isBot;
      info.kills = clampInt(c.kills, 0, 65535);
      info.deaths = clampInt(c.deaths, 0, 65535);
      info.captures = clampInt(c.captures, 0, 65535);
      const own = state.self.get(c.id);
      if (own) own.energy = clampInt(c.energy, 0, 255);
    }
    for (const id of [...state.characters.keys()]) if (!seen.has(id)) state.characters.delete(id);
    for (const id of [...state.players.keys()]) if (!seen.has(id)) state.players.delete(id);
    for (const id of [...state.self.keys()]) if (!seen.has(id)) state.self.delete(id);
  }

  private syncProjectiles(): void {
    const { state } = this;
    const seen = new Set<string>();
    const refresh = this.syncs % this.cadence.projectileRefresh === 0;
    for (const p of this.sim.projectiles) {
      const id = String(p.id);
      seen.add(id);
      let entry = state.projectiles.get(id);
      if (!entry) {
        entry = new ProjectileState();
        entry.id = id;
        state.projectiles.set(id, entry);
        writeProjectile(entry, p, true, this.sim.tick);
      } else {
        writeProjectile(entry, p, refresh, this.sim.tick);
      }
    }
    for (const id of [...state.projectiles.keys()]) if (!seen.has(id)) state.projectiles.delete(id);
  }
}
