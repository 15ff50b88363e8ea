import type { SimEvent } from '@decla-red/game-core';
import { DEATH_VIBRATION_MS, hitVibration } from './loudness.js';
import type { SoundEngine } from './sound-engine.js';

/** Where the listener is and what it may do (vibration only on touch devices with it enabled). */
export interface FeedbackContext {
  listenerX: number;
  listenerY: number;
  canVibrate: boolean;
  vibrate(ms: number): void;
}

/**
 * Turns server events into sound and vibration: shots and hits by strength and distance, a buzz of
 * min(200, 4·damage) ms when you are hit and 150 ms when you die.
 */
export function playEvents(
  events: readonly SimEvent[],
  selfId: string,
  sound: SoundEngine,
  ctx: FeedbackContext,
): void {
  const distance = (x: number, y: number) => Math.hypot(x - ctx.listenerX, y - ctx.listenerY);
  for (const e of events) {
    switch (e.type) {
      case 'shot':
        sound.shoot(e.strength, e.shooterId === selfId ? 0 : distance(e.x, e.y));
        break;
      case 'hit':
        sound.hit(e.damage, e.targetId === selfId ? 0 : distance(e.x, e.y));
        if (e.targetId === selfId && ctx.canVibrate) ctx.vibrate(hitVibration(e.damage));
        break;
      case 'kill':
        if (e.victimId === selfId && ctx.canVibrate) ctx.vibrate(DEATH_VIBRATION_MS);
        break;
      case 'captured':
        sound.chime(0.2);
        break;
      default:
        break;
    }
  }
}
