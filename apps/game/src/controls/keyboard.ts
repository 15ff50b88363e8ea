/** Keys that move (WASD, arrows; space also means up, as in decla.red). */
const UP = new Set(['KeyW', 'ArrowUp', 'Space']);
const DOWN = new Set(['KeyS', 'ArrowDown']);
const LEFT = new Set(['KeyA', 'ArrowLeft']);
const RIGHT = new Set(['KeyD', 'ArrowRight']);

/** Whether a key code is one the game handles (so its default scrolling is prevented). */
export function isGameKey(code: string): boolean {
  return UP.has(code) || DOWN.has(code) || LEFT.has(code) || RIGHT.has(code);
}

/** Movement direction (world axes, y up, length ≤ 1) from the held key codes. */
export function keyboardMove(held: ReadonlySet<string>): { x: number; y: number } {
  const any = (keys: Set<string>) => [...keys].some((k) => held.has(k));
  const x = (any(RIGHT) ? 1 : 0) - (any(LEFT) ? 1 : 0);
  const y = (any(UP) ? 1 : 0) - (any(DOWN) ? 1 : 0);
  const length = Math.hypot(x, y);
  return length > 0 ? { x: x / length, y: y / length } : { x: 0, y: 0 };
}
