/** Stick values below this are noise. */
const DEAD_ZONE = 0.2;

/** What a standard-mapping gamepad asks for: left stick moves, right stick aims, triggers/A shoot. */
export interface GamepadState {
  move: { x: number; y: number };
  aim: { x: number; y: number } | null;
  shoot: boolean;
}

const axis = (v: number | undefined) => (v !== undefined && Math.abs(v) > DEAD_ZONE ? v : 0);

/** Reads the first connected gamepad, or null when none is present. */
export function readGamepad(pads: ReadonlyArray<Gamepad | null> | undefined): GamepadState | null {
  const pad = pads?.find((p) => p?.connected);
  if (!pad) return null;
  const move = { x: axis(pad.axes[0]), y: -axis(pad.axes[1]) };
  const ax = axis(pad.axes[2]);
  const ay = -axis(pad.axes[3]);
  const pressed = (i: number) => pad.buttons[i]?.pressed === true;
  return {
    move,
    aim: ax !== 0 || ay !== 0 ? { x: ax, y: ay } : null,
    shoot: pressed(0) || pressed(5) || pressed(7),
  };
}
