import { describe, expect, test } from 'vitest';
import { inputFrame } from '../src/protocol/messages.js';
import {
  MAX_HEALTH,
  POINTS_PER_KILL,
  PROJECTILE_SPEED,
  TEAM_DECLA,
  TEAM_RED,
} from '../src/rules/constants.js';
import type { HitEvent, SimEvent } from '../src/sim/events.js';
import { viewFocus } from '../src/sim/interest.js';
import { Projectile } from '../src/sim/projectile.js';
import { createSimulation } from '../src/sim/simulation.js';
import { body, customWorld, farAway, regularPlanet, standOn } from './helpers.js';

function arena() {
  const sim = createSimulation({ seed: 5 });
  const planet = regularPlanet(0, 0, 0, 1000, 64);
  sim.setWorld(customWorld([planet]));
  return { sim, planet };
}

const ofType = <T extends SimEvent['type']>(events: SimEvent[], type: T) =>
  events.filter((e): e is Extract<SimEvent, { type: T }> => e.type === type);

describe('shooting', () => {
  test('a shot takes half the energy (max 40); energy regenerates 80/s', () => {
    const { sim } = arena();
    sim.addPlayer('s', 's', TEAM_DECLA);
    const s = body(sim, 's');
    farAway(s, sim);
    sim.setInput('s', inputFrame({ moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: true }));
    const shots = ofType(sim.advance(400), 'shot');
    expect(shots.length).toBeGreaterThanOrEqual(2);
    expect(shots[0]?.strength).toBeCloseTo(40);
    // 0.15 s later: 40 + 80·0.15 = 52 energy → a 26 shot.
    expect(shots[1]?.strength).toBeCloseTo(26, 0);
    sim.setInput('s', inputFrame({ moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: false }));
    sim.advance(1000);
    expect(s.energy).toBe(80);
    const p = sim.projectiles[0];
    expect(Math.hypot(p?.vx ?? 0, p?.vy ?? 0)).toBeCloseTo(PROJECTILE_SPEED);
  });
});

describe('projectiles', () => {
  test('strength fades 20/s until the projectile disappears', () => {
    const { sim } = arena();
    sim.projectiles.push(new Projectile(1, 'nobody', TEAM_RED, 50000, 50000, 2500, 0, 20, 30));
    sim.advance(1000);
    expect(sim.projectiles[0]?.strength).toBeCloseTo(10, 6);
    sim.advance(600);
    expect(sim.projectiles).toHaveLength(0);
  });

  test('bounces off surfaces twice with restitution 0.9; the third contact removes it', () => {
    const { sim } = arena();
    // A corridor between two planets: the projectile flies back and forth along y = 0.
    sim.setWorld(customWorld([regularPlanet(0, -1400, 0, 1000, 64), regularPlanet(1, 1400, 0, 1000, 64)]));
    const p = new Projectile(1, 'nobody', TEAM_RED, 0, 0, 2500, 0, 20, 40);
    sim.projectiles.push(p);
    const speeds: number[] = [];
    let lastBounces = 0;
    for (let i = 0; i < 400 && sim.projectiles.length > 0; i++) {
      sim.step();
      if (p.alive && p.bounces !== lastBounces) {
        lastBounces = p.bounces;
        speeds.push(Math.hypot(p.vx, p.vy));
      }
      expect(Math.abs(p.x)).toBeLessThan(400 - 20 + 1);
    }
    expect(speeds).toHaveLength(2);
    expect(speeds[0]).toBeCloseTo(2250, 0);
    expect(speeds[1]).toBeCloseTo(2025, 0);
    expect(sim.projectiles).toHaveLength(0);
    expect(p.bounces).toBe(3);
    expect(p.strength).toBeGreaterThan(0); // removed by the contact, not by fading
  });
});

describe('damage, death and respawn', () => {
  function duel(shooterTeam: typeof TEAM_DECLA | typeof TEAM_RED) {
    const { sim, planet } = arena();
    sim.addPlayer('victim', 'victim', TEAM_DECLA);
    sim.addPlayer('mate', 'mate', TEAM_DECLA);
    sim.addPlayer('shooter', 'shooter', shooterTeam);
    standOn(body(sim, 'victim'), planet, Math.PI / 2 + 0.3);
    standOn(body(sim, 'mate'), planet, -Math.PI / 2);
    standOn(body(sim, 'shooter'), planet, Math.PI / 2);
    sim.advance(300);
    const aim = () => {
      const v = body(sim, 'victim').head;
      const s = body(sim, 'shooter').head;
      return { x: v.x - s.x, y: v.y - s.y };
    };
    return { sim, aim };
  }

  test('shots damage an enemy until it dies; the kill scores; it respawns near a teammate after 5 s', () => {
    const { sim, aim } = duel(TEAM_RED);
    const victim = body(sim, 'victim');
    const events: SimEvent[] = [];
    for (let i = 0; i < 2000 && victim.alive; i++) {
      sim.setInput('shooter', inputFrame({ aimX: aim().x, aimY: aim().y, shoot: true }));
      events.push(...sim.step());
    }
    sim.setInput('shooter', inputFrame({ aimX: aim().x, aimY: aim().y, shoot: false }));
    const hits = ofType(events, 'hit') as HitEvent[];
    expect(hits.length).toBeGreaterThanOrEqual(3);
    const total = hits.reduce((s, h) => s + h.damage, 0);
    expect(total).toBeGreaterThanOrEqual(MAX_HEALTH);
    expect(hits.every((h) => h.damage > 0 && h.damage <= 40 && h.targetId === 'victim')).toBe(true);
    const kills = ofType(events, 'kill');
    expect(kills).toEqual([
      expect.objectContaining({ killerId: 'shooter', victimId: 'victim', team: TEAM_RED }),
    ]);
    expect(sim.scores[TEAM_RED]).toBe(POINTS_PER_KILL);
    expect(victim.alive).toBe(false);
    expect(victim.deaths).toBe(1);
    expect(body(sim, 'shooter').kills).toBe(1);
    // Kill cam: the dead victim's view centres on the living shooter until the respawn.
    expect(victim.killerId).toBe('shooter');
    expect(viewFocus(sim, 'victim')?.id).toBe('shooter');
    expect(viewFocus(sim, 'shooter')?.id).toBe('shooter');
    const respawns = ofType(sim.advance(4900), 'respawn');
    expect(respawns).toHaveLength(0);
    const later = ofType(sim.advance(200), 'respawn');
    expect(later.map((e) => e.id)).toEqual(['victim']);
    expect(victim.alive).toBe(true);
    expect(victim.killerId).toBeNull();
    expect(viewFocus(sim, 'victim')?.id).toBe('victim');
    expect(victim.health).toBe(MAX_HEALTH);
    const mate = body(sim, 'mate');
    const d = Math.hypot(victim.x - mate.x, victim.y - mate.y);
    expect(d).toBeGreaterThan(100);
    expect(d).toBeLessThan(800);
  });

  test('a kill by a projectile whose shooter has left still scores for its team', () => {
    const { sim, planet } = arena();
    sim.addPlayer('victim', 'victim', TEAM_DECLA);
    const victim = body(sim, 'victim');
    standOn(victim, planet, Math.PI / 2);
    victim.health = 5;
    sim.projectiles.push(
      new Projectile(9, 'gone', TEAM_RED, victim.head.x - 200, victim.head.y, 2500, 0, 20, 30),
    );
    const kills = sim.advance(200).filter((e) => e.type === 'kill');
    expect(kills).toEqual([
      expect.objectContaining({ killerId: 'gone', victimId: 'victim', team: TEAM_RED }),
    ]);
    expect(sim.scores).toEqual([0, POINTS_PER_KILL]);
  });

  test('no friendly fire: teammates are not hurt and projectiles pass through them', () => {
    const { sim, aim } = duel(TEAM_DECLA);
    const events: SimEvent[] = [];
    for (let i = 0; i < 600; i++) {
      sim.setInput('shooter', inputFrame({ aimX: aim().x, aimY: aim().y, shoot: true }));
      events.push(...sim.step());
    }
    expect(ofType(events, 'shot').length).toBeGreaterThan(5);
    expect(ofType(events, 'hit')).toHaveLength(0);
    expect(body(sim, 'victim').health).toBe(MAX_HEALTH);
  });
});

describe('predicted shots (client shot ids)', () => {
  test('a requested shot fires once, tagged with its id; without energy it is refused silently', () => {
    const { sim } = arena();
    sim.addPlayer('s', 's', TEAM_DECLA);
    const s = body(sim, 's');
    farAway(s, sim);
    const idle = inputFrame({ moveX: 0, moveY: 0, aimX: 1, aimY: 0, shoot: false });
    sim.setInput('s', { ...idle, shot: 7 });
    const shots = ofType(sim.advance(400), 'shot');
    expect(shots.map((e) => e.shotId)).toEqual([7]);
    expect(sim.projectiles[0]?.shotId).toBe(7);
    s.energy = 0;
    sim.setInput('s', { ...idle, shot: 8 });
    expect(ofType(sim.advance(5), 'shot')).toEqual([]);
    // The refused request is forgotten: energy coming back does not fire it later.
    expect(ofType(sim.advance(1000), 'shot')).toEqual([]);
  });
});
