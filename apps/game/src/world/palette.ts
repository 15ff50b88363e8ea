import { NEUTRAL_BAND, TEAM_COLORS } from '@decla-red/game-core';

/** decla.red colours (reference facts): teams, neutral planets, background gradient. */
export const TEAM_RGB: readonly [readonly [number, number, number], readonly [number, number, number]] = [
  [0x40, 0x69, 0xa5],
  [0xd1, 0x56, 0x52],
];
export const NEUTRAL_RGB: readonly [number, number, number] = [82, 165, 64];
export const BACKGROUND_TOP = 'rgb(90, 38, 43)';
export const BACKGROUND_BOTTOM = 'rgb(43, 39, 73)';
/** Team colours as CSS, game-core's `TEAM_COLORS`. */
export const TEAM_CSS = TEAM_COLORS;

/**
 * Planet colour (sRGB bytes) for an ownership in [0, 1]: green while neutral, then blending toward
 * the owning team's colour as its hold grows (fully the team colour at 0 or 1).
 */
export function ownershipColor(ownership: number): [number, number, number] {
  const o = Math.min(1, Math.max(0, ownership));
  const lean = Math.abs(o - 0.5);
  if (lean < NEUTRAL_BAND) return [...NEUTRAL_RGB];
  const team = TEAM_RGB[o < 0.5 ? 0 : 1];
  const f = Math.min(1, (lean - NEUTRAL_BAND) / (0.5 - NEUTRAL_BAND));
  // Start visibly tinted at capture (35 %) so ownership reads at a glance.
  const k = 0.35 + 0.65 * f;
  return [0, 1, 2].map((i) => Math.round(NEUTRAL_RGB[i]! + (team[i]! - NEUTRAL_RGB[i]!) * k)) as [
    number,
    number,
    number,
  ];
}

export function cssRgb(rgb: readonly number[]): string {
  return `rgb(${rgb[0]}, ${rgb[1]}, ${rgb[2]})`;
}
