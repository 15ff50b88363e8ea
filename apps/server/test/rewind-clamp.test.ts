import { EventEmitter } from 'node:events';
import type { Client } from '@colyseus/core';
import { acceptRewind, applyInput, inputFrame, MAX_REWIND_MS } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { LatencyEstimate, MIN_MARGIN_MS, VIEW_DELAY_MS } from '../src/room/latency-estimate.js';

describe('rewind clamp (pure)', () => {
  it('keeps a claim inside [estimate ± margin] and the bound, replaces one outside by the estimate', () => {
    expect(acceptRewind(230, 250, 120, 250)).toEqual({ ms: 230, outside: false });
    // A 0 ms client claiming the full bound gets its estimate.
    expect(acceptRewind(250, 110, 50, 250)).toEqual({ ms: 110, outside: true });
    // Claiming too little (to dodge a fair trade) is replaced as well.
    expect(acceptRewind(0, 110, 50, 250)).toEqual({ ms: 110, outside: true });
    // Inside the window but past the bound: the bound.
    expect(acceptRewind(290, 262, 150, 250)).toEqual({ ms: 250, outside: false });
    // An estimate past the bound still yields at most the bound.
    expect(acceptRewind(600, 400, 50, 250)).toEqual({ ms: 250, outside: true });
    expect(acceptRewind(Number.NaN, 120, 50, 250)).toEqual({ ms: 120, outside: true });
    expect(acceptRewind(-20, 10, 50, 250)).toEqual({ ms: 0, outside: false });
  });
});

describe('latency estimate', () => {
  it('smooths round trips as TCP does and widens the margin with jitter', () => {
    const steady = new LatencyEstimate();
    for (let i = 0; i < 50; i++) steady.add(150);
    expect(steady.srtt).toBeCloseTo(150, 6);
    expect(steady.marginMs).toBeCloseTo(MIN_MARGIN_MS, 0);
    const jittery = new LatencyEstimate();
    for (let i = 0; i < 50; i++) jittery.add(i % 2 ? 110 : 190);
    expect(jittery.srtt).toBeGreaterThan(130);
    expect(jittery.srtt).toBeLessThan(170);
    expect(jittery.marginMs).toBeGreaterThan(MIN_MARGIN_MS + 100);
  });

  it('gives the simulation a window that replaces a claim outside it and counts it', () => {
    const estimate = new LatencyEstimate();
    expect(estimate.window).toBeNull(); // no measurement yet: only the hard bound
    for (let i = 0; i < 20; i++) estimate.add(2);
    const ch = {
      ...inputFrame(),
      shootOnce: false,
      rewindTicks: 0,
      pendingShotId: 0,
      rewindWindow: estimate.window,
    };
    // 50 ticks at 200 Hz = 250 ms claimed by a 2 ms client, ~114.5 ms expected.
    expect(applyInput(ch, inputFrame({ viewTick: 950 }), 1000, 50, 5)).toBe(true);
    expect(ch.rewindTicks * 5).toBeCloseTo(2 + VIEW_DELAY_MS + 12.5, -1);
    expect(ch.rewindTicks * 5).toBeLessThan(MAX_REWIND_MS);
    // An honest claim (~115 ms = 23 ticks) passes unchanged.
    expect(applyInput(ch, inputFrame({ viewTick: 977 }), 1000, 50, 5)).toBe(false);
    expect(ch.rewindTicks).toBe(23);
    expect(applyInput(ch, inputFrame(), 1000, 50, 5)).toBe(false);
    expect(ch.rewindTicks).toBe(0);
  });

  it('measures with its own ping frames, ignoring pongs it did not ask for', () => {
    const socket = Object.assign(new EventEmitter(), {
      readyState: 1,
      pings: [] as Buffer[],
      ping(data: Buffer) {
        this.pings.push(data);
      },
    });
    let now = 1000;
    const estimate = new LatencyEstimate();
    estimate.attach({ ref: socket } as unknown as Client, () => now);
    expect(socket.pings).toHaveLength(1);
    now += 40;
    socket.emit('pong', Buffer.alloc(0)); // Colyseus' heartbeat
    socket.emit('pong', socket.pings[0]);
    socket.emit('pong', socket.pings[0]); // answered twice: counted once
    expect(estimate.samples).toBe(1);
    expect(estimate.srtt).toBe(40);
    socket.emit('close');
    expect(socket.listenerCount('pong')).toBe(0);
  });
});
