import { BACKGROUND_GRADIENT, NEUTRAL_BAND, NEUTRAL_COLOR, TEAM_COLORS } from '@decla-red/game-core';

/** sRGB bytes of a `#rrggbb` colour. */
export function hexRgb(hex: string): [number, number, number] {
  const n = Number.parseInt(hex.slice(1, 7), 16);
  return [(n >> 16) & 0xff, (n >> 8) & 0xff, n & 0xff];
}

/** Team colours as sRGB bytes, from game-core's `TEAM_COLORS` (the reference facts). */
export const TEAM_RGB: readonly [readonly [number, number, number], readonly [number, number, number]] = [
  hexRgb(TEAM_COLORS[0]),
  hexRgb(TEAM_COLORS[1]),
];
/** Neutral planets' colour as sRGB bytes, from game-core's `NEUTRAL_COLOR`. */
export const NEUTRAL_RGB: readonly [number, number, number] = hexRgb(NEUTRAL_COLOR);
/** The background gradient's ends as CSS, from game-core's `BACKGROUND_GRADIENT`. */
export const BACKGROUND_TOP = cssRgb(hexRgb(BACKGROUND_GRADIENT[0]));
export const BACKGROUND_BOTTOM = cssRgb(hexRgb(BACKGROUND_GRADIENT[1]));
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

/** CSS `rgb()` of sRGB bytes. */
export function cssRgb(rgb: readonly number[]): string {
  return `rgb(${rgb[0]}, ${rgb[1]}, ${rgb[2]})`;
}

/**
 * Writes the palette into the stylesheet's custom properties (`--decla`, `--red`, `--neutral`,
 * `--bg-top`, `--bg-bottom`), so the HUD's CSS takes its colours from game-core too. Called once
 * at start-up (main.tsx), before the first render.
 */
export function applyPaletteToCss(style: CSSStyleDeclaration): void {
  style.setProperty('--decla', TEAM_CSS[0]);
  style.setProperty('--red', TEAM_CSS[1]);
  style.setProperty('--neutral', cssRgb(NEUTRAL_RGB));
  style.setProperty('--bg-top', BACKGROUND_TOP);
  style.setProperty('--bg-bottom', BACKGROUND_BOTTOM);
}
