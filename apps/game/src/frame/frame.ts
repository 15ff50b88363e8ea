import type { PlanetShape } from '@decla-red/game-core';

/** A circle in world units. */
export interface Circle {
  x: number;
  y: number;
  r: number;
}

/** A character ready to draw and to label. */
export interface CharacterFrame {
  readonly id: string;
  readonly team: number;
  readonly isSelf: boolean;
  readonly alive: boolean;
  readonly health: number;
  readonly x: number;
  readonly y: number;
  readonly angle: number;
  /** Head, left foot, right foot in world units. */
  readonly circles: readonly [Circle, Circle, Circle];
  /** Direction the eyes look (unit vector, world axes). */
  readonly lookX: number;
  readonly lookY: number;
}

export interface ProjectileFrame {
  readonly id: string;
  readonly team: number;
  readonly x: number;
  readonly y: number;
  readonly strength: number;
}

export interface PlanetFrame {
  readonly id: string;
  readonly shape: PlanetShape;
  /** 0 decla … 1 red. */
  readonly ownership: number;
}

export interface LampFrame {
  readonly id: string;
  readonly x: number;
  readonly y: number;
  readonly color: string;
  readonly intensity: number;
}

/** World rectangle on screen: centre and size in world units (y up). */
export interface ViewRect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** Everything one rendered frame shows; rebuilt every animation frame, read by the canvas and HUD. */
export interface FrameState {
  now: number;
  view: ViewRect;
  planets: PlanetFrame[];
  lamps: LampFrame[];
  characters: CharacterFrame[];
  projectiles: ProjectileFrame[];
  /** Directions (radians, 0 = +x, counter-clockwise) to living characters outside the view. */
  allies: number[];
  enemies: number[];
  /** While you are dead: the killer the camera follows (kill cam), else null. */
  following: string | null;
}

export function emptyFrame(): FrameState {
  return {
    now: 0,
    view: { x: 0, y: 0, width: 3840, height: 2160 },
    planets: [],
    lamps: [],
    characters: [],
    projectiles: [],
    allies: [],
    enemies: [],
    following: null,
  };
}

/** World position of a circle given in the character frame: origin + rotate(local, angle). */
export function toWorld(x: number, y: number, angle: number, lx: number, ly: number, r: number): Circle {
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  return { x: x + lx * c - ly * s, y: y + lx * s + ly * c, r };
}
