// @vitest-environment jsdom
import { createSimulation, PHYSICS_HZ, SHOT_INTERVAL } from '@decla-red/game-core';
import { afterEach, describe, expect, it } from 'vitest';
import { InputController, PRESS_SHOT } from './input-controller.js';
import { TouchJoystick } from './joystick.js';
import { KeyLatch, PressLatch } from './press-latch.js';

describe('press latch', () => {
  it('hands out a press released before the read, once', () => {
    const b = new PressLatch();
    b.press();
    b.release();
    expect(b.read()).toEqual({ held: false, pressed: true });
    expect(b.read()).toEqual({ held: false, pressed: false });
  });

  it('reports a held button as its press first, then as held; repeats while down are one press', () => {
    const b = new PressLatch();
    b.press();
    b.press();
    expect(b.read()).toEqual({ held: false, pressed: true });
    expect(b.read()).toEqual({ held: true, pressed: false });
    b.release();
    expect(b.read()).toEqual({ held: false, pressed: false });
  });

  it('gives two presses between two reads to two reads', () => {
    const b = new PressLatch();
    b.press();
    b.release();
    b.press();
    b.release();
    expect(b.read().pressed).toBe(true);
    expect(b.read().pressed).toBe(true);
    expect(b.read().pressed).toBe(false);
  });

  it('keys tapped between reads count as held in the next read only', () => {
    const k = new KeyLatch();
    k.press('KeyD');
    k.release('KeyD');
    expect(k.read().has('KeyD')).toBe(true);
    expect(k.read().has('KeyD')).toBe(false);
  });
});

describe('touch latch', () => {
  it('a second finger lifted before any frame read it shoots once, as a tap there', () => {
    const j = new TouchJoystick();
    j.start(1, 100, 100);
    j.move(1, 100, 40);
    j.start(2, 300, 50);
    j.end(2);
    expect(j.takeTap()).toEqual({ x: 300, y: 50 });
    j.start(3, 200, 60);
    expect(j.readShooter()).toEqual({ x: 200, y: 60 });
    j.end(3);
    expect(j.takeTap()).toBeNull();
  });
});

describe('input controller on slow frames', () => {
  let controller: InputController | undefined;
  afterEach(() => controller?.dispose());

  const press = (el: HTMLElement, hold: boolean) => {
    el.dispatchEvent(new MouseEvent('mousedown', { button: 0, clientX: 50, clientY: 10, bubbles: true }));
    if (!hold) window.dispatchEvent(new MouseEvent('mouseup', { button: 0, bubbles: true }));
  };

  it('a click between two frames fires one shot in the simulation, at 150 ms frames', () => {
    const el = document.createElement('div');
    document.body.append(el);
    controller = new InputController(el);
    const sim = createSimulation({ seed: 1, worldSize: 1000, stepHz: PHYSICS_HZ, botCount: 0 });
    sim.addPlayer('p', 'p', 0, false);
    let shots = 0;
    let now = 0;
    // 20 clicks, one every 300 ms (longer than the shot interval), frames of 150 ms; every other
    // click is still held when its frame reads it (released after the read): one shot each either way.
    for (let frame = 0; frame < 40; frame++) {
      const held = frame % 4 === 2;
      if (frame % 2 === 0) press(el, held);
      const input = controller.read(now, { x: 0, y: 0 });
      if (held) window.dispatchEvent(new MouseEvent('mouseup', { button: 0 }));
      expect(input.shoot).toBe(false);
      if (frame % 2 === 0) expect(input.shot).toBe(PRESS_SHOT);
      else expect(input.shot).toBeUndefined();
      sim.setInput('p', input);
      shots += sim.advance(150).filter((e) => e.type === 'shot').length;
      now += 150;
    }
    expect(SHOT_INTERVAL * 1000).toBeLessThan(300);
    expect(shots).toBe(20);
  });

  it('held fire keeps firing at the shot interval, not once per frame', () => {
    const el = document.createElement('div');
    controller = new InputController(el);
    el.dispatchEvent(new MouseEvent('mousedown', { button: 0, clientX: 50, clientY: 10 }));
    const sim = createSimulation({ seed: 1, worldSize: 1000, stepHz: PHYSICS_HZ, botCount: 0 });
    sim.addPlayer('p', 'p', 0, false);
    let shots = 0;
    for (let frame = 0; frame < 20; frame++) {
      const input = controller.read(frame * 100, { x: 0, y: 0 });
      expect(input.shoot).toBe(frame > 0);
      expect(input.shot).toBe(frame === 0 ? PRESS_SHOT : undefined);
      sim.setInput('p', input);
      shots += sim.advance(100).filter((e) => e.type === 'shot').length;
    }
    // 2 s held: one shot per interval (150 ms), energy allowing; never one per frame (20).
    expect(shots).toBeGreaterThanOrEqual(Math.floor(2 / SHOT_INTERVAL) - 1);
    expect(shots).toBeLessThanOrEqual(Math.ceil(2 / SHOT_INTERVAL) + 1);
  });
});
