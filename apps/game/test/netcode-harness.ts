import { createSimulation, type InputFrame, inputFrame, Rng, TEAM_DECLA } from '@decla-red/game-core';
import { CoreStepper } from '../src/prediction/core-stepper.js';
import { Predictor, type PredictorOptions } from '../src/prediction/predictor.js';

/** Options of {@link runLatencyScenario}. */
export interface LatencyScenario {
  /** One-way delay of each direction, ms. */
  oneWayMs: number;
  /** Uniform jitter added to each message's delay (±), ms. */
  jitterMs: number;
  durationMs?: number;
  seed?: number;
  frameMs?: number;
  patchMs?: number;
  predictor?: PredictorOptions;
}

/** What the scenario measured. */
export interface LatencyReport {
  /** Errors between the server's state and our prediction of the same moment (world units). */
  meanError: number;
  p95Error: number;
  maxError: number;
  /** Largest per-frame movement of the drawn character caused by corrections (world units). */
  maxVisibleCorrection: number;
  /** Snaps (errors beyond the snap distance) after the first placement. */
  snaps: number;
  /** Distance between the drawn and the server's character once both came to rest. */
  restingError: number;
  patches: number;
}

interface InFlight<T> {
  at: number;
  value: T;
}

/**
 * A server simulation and a predicting client joined by a fake network with latency and jitter
 * (in-order delivery, like a WebSocket). The client changes its input every 0.3–0.9 s, stops for
 * the last 1.5 s, and the report says how far prediction and server disagreed and how much of that
 * disagreement became visible motion.
 */
export function runLatencyScenario(scenario: LatencyScenario): LatencyReport {
  const duration = scenario.durationMs ?? 10_000;
  const frameMs = scenario.frameMs ?? 1000 / 60;
  const patchMs = scenario.patchMs ?? 50;
  // game-core's seeded generator, so the scenario's jitter and inputs repeat exactly.
  const prng = new Rng(scenario.seed ?? 7);
  const random = () => prng.next();
  const delay = () => scenario.oneWayMs + (random() * 2 - 1) * scenario.jitterMs;

  const server = createSimulation({ seed: scenario.seed ?? 7, botCount: 0, scoreLimit: 1e9 });
  server.addPlayer('p', 'p', TEAM_DECLA, false);
  const stepper = new CoreStepper(server.round.seed, server.options.worldSize, TEAM_DECLA);
  const predictor = new Predictor(stepper, scenario.predictor);

  const up: InFlight<InputFrame>[] = [];
  const down: InFlight<{ x: number; y: number; vx: number; vy: number; angle: number }>[] = [];
  let lastUp = 0;
  let lastDown = 0;
  let input = inputFrame({ aimX: 1 });
  let nextChange = 0;
  let nextFrame = 0;
  let nextPatch = 0;
  const errors: number[] = [];
  let maxVisible = 0;
  let lastOffset = { x: 0, y: 0 };
  let snapsAtStart = -1;

  for (let now = 0; now <= duration; now += 1) {
    // Server: apply delivered inputs, step 1 ms, patch at the patch rate.
    while (up.length > 0 && (up[0] as InFlight<InputFrame>).at <= now) {
      const m = (up.shift() as InFlight<InputFrame>).value;
      server.setInput('p', { ...m, shoot: false });
    }
    server.advance(1);
    if (now >= nextPatch) {
      nextPatch += patchMs;
      const c = server.character('p');
      if (c) {
        // Quantised like the schema: float32 position and angle, whole-unit int16 velocity.
        const value = {
          x: Math.fround(c.x),
          y: Math.fround(c.y),
          vx: Math.round(c.vx),
          vy: Math.round(c.vy),
          angle: Math.fround(c.angle),
        };
        lastDown = Math.max(lastDown, now + delay());
        down.push({ at: lastDown, value });
      }
    }
    // Client: receive patches, then render frames.
    while (down.length > 0 && (down[0] as InFlight<unknown>).at <= now) {
      const state = (
        down.shift() as InFlight<{ x: number; y: number; vx: number; vy: number; angle: number }>
      ).value;
      const wasActive = predictor.active;
      const error = predictor.reconcile(now, state, scenario.oneWayMs * 2);
      if (wasActive) errors.push(error);
      else snapsAtStart = predictor.snaps;
    }
    if (now >= nextFrame) {
      nextFrame += frameMs;
      if (now >= nextChange && now < duration - 1500) {
        const angle = random() * Math.PI * 2;
        const moving = random() < 0.8;
        input = inputFrame({
          moveX: moving ? Math.cos(angle) : 0,
          moveY: moving ? Math.sin(angle) : 0,
          aimX: Math.cos(angle),
          aimY: Math.sin(angle),
        });
        nextChange = now + 300 + random() * 600;
        lastUp = Math.max(lastUp, now + delay());
        up.push({ at: lastUp, value: input });
      } else if (now >= duration - 1500 && (input.moveX !== 0 || input.moveY !== 0)) {
        input = { ...input, moveX: 0, moveY: 0 };
        lastUp = Math.max(lastUp, now + delay());
        up.push({ at: lastUp, value: input });
      }
      const before = predictor.offset;
      predictor.advance(now, input);
      const after = predictor.offset;
      // The offset only changes by decay between frames (nudges move body and offset oppositely),
      // so this is exactly how far corrections moved the drawn character this frame.
      if (predictor.active)
        maxVisible = Math.max(maxVisible, Math.hypot(after.x - before.x, after.y - before.y));
      lastOffset = after;
    }
  }
  void lastOffset;
  const sorted = [...errors].sort((a, b) => a - b);
  const c = server.character('p');
  const pose = predictor.pose({ x: 0, y: 0, angle: 0 });
  return {
    meanError: errors.reduce((s, e) => s + e, 0) / Math.max(1, errors.length),
    p95Error: sorted[Math.floor(sorted.length * 0.95)] ?? 0,
    maxError: sorted[sorted.length - 1] ?? 0,
    maxVisibleCorrection: maxVisible,
    snaps: predictor.snaps - Math.max(0, snapsAtStart),
    restingError: c ? Math.hypot(pose.x - c.x, pose.y - c.y) : Number.POSITIVE_INFINITY,
    patches: errors.length,
  };
}
