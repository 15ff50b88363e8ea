import { Projectile } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import type { ProjectileFrame } from '../frame/frame.js';
import { Predictor, type Stepper } from './predictor.js';
import { ShotPredictor } from './shot-predictor.js';

const still: Stepper = {
  state: { x: 0, y: 0, vx: 0, vy: 0, angle: 0 },
  reset() {},
  nudge() {},
  advance() {},
};

describe('ShotPredictor drawn muzzle', () => {
  it('carries the drawn character offset of the moment of firing and fades it like the character', () => {
    // A character drawn 100 units right of its simulated body (a correction still fading).
    const predictor = new Predictor(still);
    const drawn = {
      offset: { x: 100, y: 0 },
      fadedLength: (l: number, ms: number) => predictor.fadedLength(l, ms),
    };
    const shots = new ShotPredictor();
    const p = new Projectile(1, 'me', 0, 71, 0, 0, 0, 20, 40);
    const source = {
      sim: { tick: 0, dt: 0.005 },
      energy: 100,
      newShots: () => (p.id === 1 && shots.size === 0 ? [{ projectile: p, tick: 0 }] : []),
      nudgeEnergy() {},
    };
    shots.step(0, source, 'me', 0, 150, drawn);
    const out: ProjectileFrame[] = [];
    shots.draw(out);
    expect(out[0]?.x).toBeCloseTo(171, 6);
    // One 16 ms frame later the character's offset faded by the predictor's law; the shot's too.
    shots.step(16, source, 'me', 0, 150, drawn);
    out.length = 0;
    shots.draw(out);
    expect(out[0]?.x).toBeCloseTo(71 + predictor.fadedLength(100, 16), 6);
    // The law is capped (150 u/s by default): 2.4 units in 16 ms, not the exponential 12.5.
    expect(predictor.fadedLength(100, 16)).toBeCloseTo(97.6, 6);
  });
});
