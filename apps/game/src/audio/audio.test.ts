import type { SimEvent } from '@decla-red/game-core';
import { describe, expect, it, vi } from 'vitest';
import { playEvents } from './game-feedback.js';
import { eventGain, hitVibration } from './loudness.js';
import { SoundEngine } from './sound-engine.js';

describe('loudness and vibration', () => {
  it('follow the event strength and distance', () => {
    expect(eventGain(40)).toBeCloseTo(1);
    expect(eventGain(10)).toBeLessThan(eventGain(30));
    expect(eventGain(40, 2000)).toBeLessThan(eventGain(40, 0));
    expect(eventGain(40, 5000)).toBe(0);
    expect(hitVibration(10)).toBe(40);
    expect(hitVibration(80)).toBe(200);
  });

  it('routes hits on you to a sound by damage and a vibration', () => {
    const sound = new SoundEngine();
    const hit = vi.spyOn(sound, 'hit');
    const vibrate = vi.fn();
    const events: SimEvent[] = [
      { type: 'hit', tick: 1, projectileId: 1, shooterId: 'b', targetId: 'me', damage: 25, x: 0, y: 0 },
      { type: 'kill', tick: 1, killerId: 'b', victimId: 'me', team: 1 },
    ];
    playEvents(events, 'me', sound, { listenerX: 0, listenerY: 0, canVibrate: true, vibrate });
    expect(hit).toHaveBeenCalledWith(25, 0);
    expect(vibrate.mock.calls).toEqual([[100], [150]]);
  });

  it('is silent and safe without Web Audio', () => {
    const sound = new SoundEngine();
    expect(() => {
      sound.unlock();
      sound.shoot(20);
      sound.configure(false, false);
    }).not.toThrow();
  });
});
