import { type InputFrame, inputFrame } from '@decla-red/game-core';
import { readGamepad } from './gamepad.js';
import { TouchJoystick } from './joystick.js';
import { isGameKey, keyboardMove } from './keyboard.js';

/** How long a tap keeps the trigger held, so the server sees at least one input with it. */
const TAP_SHOT_MS = 120;

/**
 * Collects keyboard, mouse, touch and gamepad input on an element and turns it into the game's
 * {@link InputFrame} each frame (seq 0: the pacer stamps it). Aim directions are taken from the
 * own character's position on screen (passed in by the caller, since only the renderer knows it);
 * with no aim (no pointer yet, or the pointer on the character) the aim is zero, which the
 * character reads as "keep the last aim" (game-core's `applyInput`).
 */
export class InputController {
  readonly held = new Set<string>();
  readonly joystick = new TouchJoystick();
  private mouse: { x: number; y: number } | null = null;
  private mouseDown = false;
  private tapShotUntil = 0;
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
      this.held.add(e.code);
    });
    on(window, 'keyup', (e) => this.held.delete(e.code));
    on(window, 'blur', () => {
      this.held.clear();
      this.mouseDown = false;
      this.joystick.reset();
    });
    on(element, 'mousemove', (e) => {
      this.mouse = this.local(e.clientX, e.clientY);
    });
    on(element, 'mousedown', (e) => {
      if (e.button !== 0) return;
      this.mouse = this.local(e.clientX, e.clientY);
      this.mouseDown = true;
    });
    on(window, 'mouseup', () => {
      this.mouseDown = false;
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
    let move = keyboardMove(this.held);
    const stick = this.joystick.direction;
    if (stick.x !== 0 || stick.y !== 0) move = stick;
    let aim = this.mouse ? toAim(this.mouse) : NO_AIM;
    let shoot = this.mouseDown;
    const tap = this.joystick.takeTap();
    if (tap) {
      this.tapShotUntil = now + TAP_SHOT_MS;
      this.tapAim = toAim(tap);
    }
    const shooter = this.joystick.shooter;
    if (shooter) {
      aim = toAim(shooter);
      shoot = true;
    } else if (now < this.tapShotUntil && this.tapAim) {
      aim = this.tapAim;
      shoot = true;
    } else if (this.usedTouch && (stick.x !== 0 || stick.y !== 0)) {
      aim = stick;
    }
    const pad = readGamepad(typeof navigator !== 'undefined' ? navigator.getGamepads?.() : undefined);
    if (pad) {
      if (pad.move.x !== 0 || pad.move.y !== 0) move = pad.move;
      if (pad.aim) aim = pad.aim;
      shoot = shoot || pad.shoot;
    }
    return inputFrame({ moveX: move.x, moveY: move.y, aimX: aim.x, aimY: aim.y, shoot });
  }

  dispose(): void {
    for (const fn of this.cleanup) fn();
    this.cleanup.length = 0;
  }
}

/** A zero aim: the character keeps its last one. */
const NO_AIM = { x: 0, y: 0 } as const;

function isTypingTarget(target: EventTarget | null): boolean {
  return target instanceof HTMLInputElement || target instanceof HTMLTextAreaElement;
}
