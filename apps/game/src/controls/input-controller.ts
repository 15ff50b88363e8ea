import { type InputFrame, inputFrame } from '@decla-red/game-core';
import { readGamepad } from './gamepad.js';
import { TouchJoystick } from './joystick.js';
import { isGameKey, keyboardMove } from './keyboard.js';
import { KeyLatch, PressLatch } from './press-latch.js';

/** How long a tap's aim holds, so a shot the interval delays still goes where the finger was. */
const TAP_AIM_MS = 120;
/** Gamepads have no events: while one is connected it is polled this often (ms) between frames. */
const PAD_POLL_MS = 8;

/**
 * A frame with a press (click, tap, trigger) carries `shot: 1`: game-core's `applyInput` reads any
 * `shot` as one requested shot, fired as soon as energy and the shot interval allow, even when the
 * button was released before the frame (press-latch.ts). The session numbers the real shots.
 */
export const PRESS_SHOT = 1;

/**
 * Collects keyboard, mouse, touch and gamepad input on an element and turns it into the game's
 * {@link InputFrame} each frame (seq 0: the pacer stamps it). Aim directions are taken from the
 * own character's position on screen (passed in by the caller, since only the renderer knows it);
 * with no aim (no pointer yet, or the pointer on the character) the aim is zero, which the
 * character reads as "keep the last aim" (game-core's `applyInput`). No press is lost to a slow
 * frame: mouse, keys, taps and the gamepad are latched between reads (press-latch.ts).
 */
export class InputController {
  private readonly keys = new KeyLatch();
  readonly joystick = new TouchJoystick();
  private mouse: { x: number; y: number } | null = null;
  private readonly button = new PressLatch();
  private readonly pad = new PressLatch();
  private padPoll: ReturnType<typeof setInterval> | undefined;
  private tapAimUntil = 0;
  private tapAim: { x: number; y: number } | null = null;
  /** True after the first touch: the HUD then shows touch hints and vibration settings. */
  usedTouch = false;
  private readonly cleanup: (() => void)[] = [];

  constructor(private readonly element: HTMLElement) {
    const on = <K extends keyof HTMLElementEventMap>(
      target: HTMLElement | Window,
      type: K,
      fn: (e: HTMLElementEventMap[K]) => void,
      options?: AddEventListenerOptions,
    ) => {
      target.addEventListener(type, fn as EventListener, options);
      this.cleanup.push(() => target.removeEventListener(type, fn as EventListener, options));
    };
    on(window, 'keydown', (e) => {
      if (isTypingTarget(e.target)) return;
      if (isGameKey(e.code)) e.preventDefault();
      this.keys.press(e.code);
    });
    on(window, 'keyup', (e) => this.keys.release(e.code));
    on(window, 'blur', () => {
      this.keys.reset();
      this.button.reset();
      this.pad.reset();
      this.joystick.reset();
    });
    on(element, 'mousemove', (e) => {
      this.mouse = this.local(e.clientX, e.clientY);
    });
    on(element, 'mousedown', (e) => {
      if (e.button !== 0) return;
      this.mouse = this.local(e.clientX, e.clientY);
      this.button.press();
    });
    on(window, 'mouseup', (e) => {
      if (e.button === 0) this.button.release();
    });
    const touch = (e: TouchEvent, fn: (id: number, x: number, y: number) => void) => {
      e.preventDefault();
      this.usedTouch = true;
      for (const t of Array.from(e.changedTouches)) {
        const p = this.local(t.clientX, t.clientY);
        fn(t.identifier, p.x, p.y);
      }
    };
    on(element, 'touchstart', (e) => touch(e, (id, x, y) => this.joystick.start(id, x, y)), {
      passive: false,
    });
    on(element, 'touchmove', (e) => touch(e, (id, x, y) => this.joystick.move(id, x, y)), { passive: false });
    on(element, 'touchend', (e) => touch(e, (id) => this.joystick.end(id)), { passive: false });
    on(element, 'touchcancel', (e) => touch(e, (id) => this.joystick.end(id)), { passive: false });
  }

  private local(clientX: number, clientY: number): { x: number; y: number } {
    const rect = this.element.getBoundingClientRect();
    return { x: clientX - rect.left, y: clientY - rect.top };
  }

  /** This frame's input; `self` is the own character's position on screen in CSS px. */
  read(now: number, self: { x: number; y: number }): InputFrame {
    const toAim = (p: { x: number; y: number }) => {
      const dx = p.x - self.x;
      const dy = self.y - p.y;
      return Math.hypot(dx, dy) > 1 ? { x: dx, y: dy } : NO_AIM;
    };
    let move = keyboardMove(this.keys.read());
    const stick = this.joystick.direction;
    if (stick.x !== 0 || stick.y !== 0) move = stick;
    let aim = this.mouse ? toAim(this.mouse) : NO_AIM;
    const mouse = this.button.read();
    let shoot = mouse.held;
    let pressed = mouse.pressed;
    const tap = this.joystick.takeTap();
    if (tap) {
      this.tapAimUntil = now + TAP_AIM_MS;
      this.tapAim = toAim(tap);
      pressed = true;
    }
    const shooter = this.joystick.readShooter();
    if (shooter) {
      aim = toAim(shooter);
      shoot = true;
    } else if (now < this.tapAimUntil && this.tapAim) {
      aim = this.tapAim;
    } else if (this.usedTouch && (stick.x !== 0 || stick.y !== 0)) {
      aim = stick;
    }
    const pad = this.pollPad();
    if (pad) {
      if (pad.move.x !== 0 || pad.move.y !== 0) move = pad.move;
      if (pad.aim) aim = pad.aim;
      const trigger = this.pad.read();
      shoot = shoot || trigger.held;
      pressed = pressed || trigger.pressed;
    }
    const frame = inputFrame({ moveX: move.x, moveY: move.y, aimX: aim.x, aimY: aim.y, shoot });
    if (pressed) frame.shot = PRESS_SHOT;
    return frame;
  }

  /** Reads the gamepad into its latch; while one is connected, also every {@link PAD_POLL_MS}. */
  private pollPad(): ReturnType<typeof readGamepad> {
    const pad = readGamepad(typeof navigator !== 'undefined' ? navigator.getGamepads?.() : undefined);
    if (pad) this.pad.set(pad.shoot);
    if (pad && this.padPoll === undefined) {
      this.padPoll = setInterval(() => {
        if (this.pollPad() === null) this.stopPadPoll();
      }, PAD_POLL_MS);
    }
    return pad;
  }

  private stopPadPoll(): void {
    if (this.padPoll !== undefined) clearInterval(this.padPoll);
    this.padPoll = undefined;
  }

  dispose(): void {
    this.stopPadPoll();
    for (const fn of this.cleanup) fn();
    this.cleanup.length = 0;
  }
}

/** A zero aim: the character keeps its last one. */
const NO_AIM = { x: 0, y: 0 } as const;

function isTypingTarget(target: EventTarget | null): boolean {
  return target instanceof HTMLInputElement || target instanceof HTMLTextAreaElement;
}
