import { MAX_SHOT_STRENGTH } from '@decla-red/game-core';

/** Sounds fade with distance from the view centre; silent beyond this (world units). */
const HEARING_DISTANCE = 4000;

/**
 * Gain (0–1) of a game sound: proportional to the event's strength (shot strength, hit damage;
 * full at game-core's `MAX_SHOT_STRENGTH`),
 * with a floor so weak events stay audible, and fading with distance from the listener.
 */
export function eventGain(strength: number, distance = 0): number {
  const s = Math.min(1, Math.max(0, strength / MAX_SHOT_STRENGTH));
  const near = Math.max(0, 1 - Math.max(0, distance) / HEARING_DISTANCE);
  return (0.15 + 0.85 * s) * near * near;
}

/** Vibration length for a hit on you: min(200, 4·damage) ms (decla.red); death vibrates 150 ms. */
export function hitVibration(damage: number): number {
  return Math.min(200, Math.max(0, Math.round(4 * damage)));
}
export const DEATH_VIBRATION_MS = 150;
