import type { Character, CircleBody } from './character.js';
import { syncFrame } from './physics.js';

/** Circles of a character stay within this of its frame origin (head top 115 plus spring stretch). */
const REACH = 200;

function separate(a: CircleBody, b: CircleBody): boolean {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const rr = a.r + b.r;
  const d2 = dx * dx + dy * dy;
  if (d2 >= rr * rr) return false;
  const d = Math.sqrt(d2);
  // Coincident centres: push apart along x (deterministic, no randomness needed).
  const nx = d > 1e-9 ? dx / d : 1;
  const ny = d > 1e-9 ? dy / d : 0;
  const push = (rr - d) / 2;
  a.x -= nx * push;
  a.y -= ny * push;
  b.x += nx * push;
  b.y += ny * push;
  // Remove the approaching part of the relative velocity (perfectly inelastic, equal masses).
  const vn = (b.vx - a.vx) * nx + (b.vy - a.vy) * ny;
  if (vn < 0) {
    a.vx += (nx * vn) / 2;
    a.vy += (ny * vn) / 2;
    b.vx -= (nx * vn) / 2;
    b.vy -= (ny * vn) / 2;
  }
  return true;
}

/**
 * Living characters are solid to each other: overlapping circles of two characters are pushed
 * apart equally and stop approaching. Pairs are visited in roster order, so the result is
 * deterministic; a box test skips distant pairs.
 */
export function separateCharacters(characters: readonly Character[]): void {
  const n = characters.length;
  for (let i = 0; i < n; i++) {
    const a = characters[i] as Character;
    if (!a.alive) continue;
    for (let j = i + 1; j < n; j++) {
      const b = characters[j] as Character;
      if (!b.alive || Math.abs(a.x - b.x) > 2 * REACH || Math.abs(a.y - b.y) > 2 * REACH) continue;
      let touched = false;
      for (const ca of a.circles) for (const cb of b.circles) touched = separate(ca, cb) || touched;
      if (touched) {
        syncFrame(a);
        syncFrame(b);
      }
    }
  }
}
