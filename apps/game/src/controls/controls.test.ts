import { describe, expect, it } from 'vitest';
import { readGamepad } from './gamepad.js';
import { TouchJoystick } from './joystick.js';
import { keyboardMove } from './keyboard.js';

describe('keyboard', () => {
  it('maps WASD, arrows and space to a unit world-space direction', () => {
    expect(keyboardMove(new Set(['KeyD']))).toEqual({ x: 1, y: 0 });
    expect(keyboardMove(new Set(['Space'])).y).toBe(1);
    const diagonal = keyboardMove(new Set(['ArrowLeft', 'ArrowDown']));
    expect(diagonal.x).toBeCloseTo(-Math.SQRT1_2);
    expect(diagonal.y).toBeCloseTo(-Math.SQRT1_2);
    expect(keyboardMove(new Set(['KeyA', 'KeyD']))).toEqual({ x: 0, y: 0 });
  });
});

describe('touch joystick', () => {
  it('becomes a joystick only after an 8 px drag and moves with y up', () => {
    const j = new TouchJoystick();
    j.start(1, 100, 100);
    j.move(1, 105, 100);
    expect(j.knob).toBeNull();
    j.move(1, 100, 40);
    expect(j.knob).not.toBeNull();
    expect(j.direction.y).toBeCloseTo(1);
    j.end(1);
    expect(j.direction).toEqual({ x: 0, y: 0 });
    expect(j.takeTap()).toBeNull();
  });

  it('a tap shoots toward where it touched; a second finger shoots while held', () => {
    const j = new TouchJoystick();
    j.start(1, 50, 60);
    j.end(1);
    expect(j.takeTap()).toEqual({ x: 50, y: 60 });
    expect(j.takeTap()).toBeNull();
    j.start(2, 10, 10);
    j.move(2, 40, 10);
    j.start(3, 300, 200);
    expect(j.shooter).toEqual({ x: 300, y: 200 });
    expect(j.direction.x).toBeGreaterThan(0);
    j.end(3);
    expect(j.shooter).toBeNull();
  });
});

describe('gamepad', () => {
  it('reads sticks with a dead zone and shoots with A or the triggers', () => {
    const button = (pressed: boolean) => ({ pressed, touched: pressed, value: pressed ? 1 : 0 });
    const pad = {
      connected: true,
      axes: [0.1, -1, 0.9, 0],
      buttons: [
        button(false),
        button(false),
        button(false),
        button(false),
        button(false),
        button(false),
        button(false),
        button(true),
      ],
    } as unknown as Gamepad;
    const state = readGamepad([null, pad]);
    expect(state?.move).toEqual({ x: 0, y: 1 });
    expect(state?.aim).toEqual({ x: 0.9, y: -0 });
    expect(state?.shoot).toBe(true);
    expect(readGamepad([])).toBeNull();
  });
});
