/** What the controls want this frame; aim is a world-space direction. */
export interface ControlInput {
  moveX: number;
  moveY: number;
  aimX: number;
  aimY: number;
  shoot: boolean;
}
