/** Cover scenarios of the lag-compensation tests (lag-harness.ts) and how their outcomes are counted. */
import { MAX_REWIND_MS } from '../src/rules/constants.js';
import { Rng } from '../src/sim/prng.js';
import { body, customWorld, regularPlanet, standOn } from './helpers.js';
import type { Circles, LagScenario, ShotOutcome } from './lag-harness.js';
import { runLagScenario } from './lag-harness.js';

/** 150 ms round trip ± 40 ms jitter. */
export const NETWORK = { oneWayMs: 75, jitterMs: 40 } as const;

/** Shots whose screen showed a hit, and how many of those the server confirmed. */
export function agreement(outcomes: readonly ShotOutcome[]) {
  const shown = outcomes.filter((o) => o.screenHit);
  const agreed = shown.filter((o) => o.serverHit).length;
  return { shots: outcomes.length, shown: shown.length, agreed, rate: agreed / Math.max(1, shown.length) };
}

/**
 * Both stand on a planet of radius 600: the shooter on top, the target a little down the slope in
 * view. The target then walks down and around, over the horizon (the planet itself is the cover),
 * and stays there. The shooter keeps shooting at it as drawn.
 */
const COVER = { x: 0, y: 0, r: 600 };

/** Distance from point (px, py) to the segment (ax, ay)–(bx, by). */
function segmentDistance(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const f = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
  return Math.hypot(ax + dx * f - px, ay + dy * f - py);
}

/**
 * In cover behind `planet`: every line from the shooter's head to any part of the target (grown by
 * the projectile's radius) crosses the planet, taken slightly smaller than its 64-gon.
 */
function inCover(planet: typeof COVER, target: Circles, from: { x: number; y: number }): boolean {
  return target.every(([x, y, r]) => {
    const d = Math.hypot(x - from.x, y - from.y);
    const nx = (-(y - from.y) / d) * (r + 20);
    const ny = ((x - from.x) / d) * (r + 20);
    return [-1, 0, 1].every(
      (k) => segmentDistance(planet.x, planet.y, from.x, from.y, x + nx * k, y + ny * k) < planet.r * 0.98,
    );
  });
}

/**
 * Open space with one planet of radius 260 between the shooter and the target's lane: the target
 * flies left and right at full speed along y ≈ 1150 (kept there against the planet's pull),
 * passing behind the planet every crossing, while the shooter keeps shooting at it as drawn.
 */
const CROSSING_COVER = { x: 0, y: 300, r: 120 };

export function crossingRun(seed: number, phase: number): LagScenario {
  const rng = new Rng(seed * 13 + 5);
  const shots: number[] = [];
  for (let t = 1000 + phase; t < 9000; t += 200) shots.push(t);
  let heading = rng.next() < 0.5 ? 1 : -1;
  const lane = 560 + rng.next() * 80;
  const turn = 420 + rng.next() * 140;
  return {
    world: customWorld([regularPlanet(0, CROSSING_COVER.x, CROSSING_COVER.y, CROSSING_COVER.r, 64)]),
    shooterAt: { x: 0, y: 0 },
    targetAt: { x: -heading * turn, y: lane },
    targetMove: (_ms, at) => {
      if (at.x > turn) heading = -1;
      if (at.x < -turn) heading = 1;
      const dy = Math.max(-1, Math.min(1, (lane - at.y) / 150));
      const len = Math.hypot(1, dy);
      return { x: heading / len, y: dy / len };
    },
    hidden: (target, from) => inCover(CROSSING_COVER, target, from),
    holdShooter: true,
    shots,
    seed,
    durationMs: 10_000,
    ...NETWORK,
  };
}

export function coverRun(seed: number, phase: number): LagScenario {
  const shots: number[] = [];
  for (let t = 1200 + phase; t < 4000; t += 160) shots.push(t);
  const planet = regularPlanet(0, COVER.x, COVER.y, COVER.r, 64);
  return {
    world: customWorld([planet]),
    shooterAt: { x: 0, y: 0 },
    targetAt: { x: 0, y: 0 },
    setup: (server) => {
      standOn(body(server, 'S'), planet, Math.PI / 2);
      standOn(body(server, 'T'), planet, (75 * Math.PI) / 180);
    },
    // Still until 1.6 s, then down the slope (clockwise) until well over the horizon.
    targetMove: (ms, at) => {
      const a = Math.atan2(at.y, at.x);
      if (ms < 1600 || a < (20 * Math.PI) / 180) return { x: 0, y: 0 };
      return { x: Math.sin(a), y: -Math.cos(a) };
    },
    hidden: (target, from) => inCover(COVER, target, from),
    shots,
    seed,
    durationMs: 5000,
    ...NETWORK,
  };
}

/** Network and client of a cover run: one-way delay, extra view age, the server's rewind bound. */
interface CoverClient {
  oneWayMs: number;
  viewDelayMs?: number;
  maxRewindMs?: number;
}

export function coverFigures(
  { oneWayMs, viewDelayMs = 0, maxRewindMs = MAX_REWIND_MS }: CoverClient,
  run: (seed: number, phase: number) => LagScenario = coverRun,
  seeds = 16,
) {
  const outcomes: ShotOutcome[] = [];
  for (let seed = 1; seed <= seeds; seed++)
    outcomes.push(...runLagScenario({ ...run(seed, (seed * 10) % 160), oneWayMs, viewDelayMs, maxRewindMs }));
  const longHidden = outcomes.filter((o) => o.hiddenMs > MAX_REWIND_MS);
  const justHidden = outcomes.filter((o) => o.hiddenMs > 0 && o.hiddenMs <= MAX_REWIND_MS);
  const figures = {
    longHidden: longHidden.length,
    longHiddenHits: longHidden.filter((o) => o.serverHit).length,
    longHiddenShown: longHidden.filter((o) => o.screenHit).length,
    justHidden: justHidden.length,
    justHiddenHits: justHidden.filter((o) => o.serverHit).length,
    open: agreement(outcomes.filter((o) => o.hiddenMs === 0)),
  };
  console.info(
    `lag compensation, cover at ${oneWayMs * 2} ms RTT ± 40, view +${viewDelayMs} ms, bound ${maxRewindMs} ms: ${figures.longHiddenHits}/${figures.longHidden} hits on ` +
      `targets in cover > ${MAX_REWIND_MS} ms on the server (${figures.longHiddenShown} of them shown as hits on ` +
      `the shooter's screen); in cover ≤ ${MAX_REWIND_MS} ms: ${figures.justHiddenHits}/${figures.justHidden} hit; ` +
      `in the open: ${figures.open.agreed}/${figures.open.shown} shown hits confirmed`,
  );
  return figures;
}
