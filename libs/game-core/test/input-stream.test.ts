import { describe, expect, it } from 'vitest';
import type { InputFrame } from '../src/protocol/messages.js';
import { TEAM_DECLA } from '../src/rules/constants.js';
import { InputStream, seqAfter, ticksPerInput } from '../src/sim/input-stream.js';
import { Rng } from '../src/sim/prng.js';
import { createSimulation } from '../src/sim/simulation.js';

const frame = (seq: number, moveX = 0): InputFrame => ({
  seq,
  moveX,
  moveY: 0,
  aimX: 1,
  aimY: 0,
  shoot: false,
});
/** The message a client sends after producing frame `seq`: it and the two before it. */
const message = (seq: number, move: (s: number) => number = () => 0): InputFrame[] =>
  [seq - 2, seq - 1, seq].filter((s) => s >= 0).map((s) => frame(s, move(s)));

describe('InputStream', () => {
  it('de-duplicates the repeated frames and hands them out in seq order', () => {
    const stream = new InputStream();
    expect(stream.offer(message(0))).toBe(1);
    expect(stream.offer(message(1))).toBe(1);
    expect(stream.offer(message(1))).toBe(0);
    expect(stream.next()?.seq).toBe(0);
    expect(stream.offer(message(2))).toBe(1);
    expect(stream.next()?.seq).toBe(1);
    expect(stream.next()?.seq).toBe(2);
    expect(stream.next()).toBeNull();
    expect(stream.duplicates).toBe(5);
  });

  it('recovers the frames of a lost message from the next one, and of two lost from the third', () => {
    const stream = new InputStream();
    stream.offer(message(0));
    stream.next();
    // 1 and 2 lost; 3 carries 1, 2, 3.
    stream.offer(message(3));
    expect([stream.next()?.seq, stream.next()?.seq, stream.next()?.seq]).toEqual([1, 2, 3]);
  });

  it('puts a late message back in order and drops frames older than the last applied', () => {
    const stream = new InputStream(8);
    stream.offer([frame(5)]);
    stream.offer([frame(3), frame(4)]);
    expect(stream.next()?.seq).toBe(3);
    stream.offer([frame(2)]);
    expect([stream.next()?.seq, stream.next()?.seq, stream.next()]).toEqual([4, 5, null]);
  });

  it('bounds the backlog to 2 waiting frames, skipping the oldest', () => {
    const stream = new InputStream();
    for (let s = 0; s < 10; s++) stream.offer([frame(s)]);
    expect(stream.next()?.seq).toBe(7);
    expect(stream.backlog).toBe(2);
    expect(stream.skipped).toBe(7);
  });

  it('keeps the trigger of a skipped frame, with its view', () => {
    const stream = new InputStream();
    stream.offer([{ ...frame(0), shoot: true, viewTick: 40 }, frame(1), frame(2), frame(3)]);
    expect(stream.next()).toEqual({ ...frame(1), shoot: true, viewTick: 40 });
  });

  it('follows the uint32 wrap and a client that restarted its count', () => {
    expect(seqAfter(0, 0xffffffff)).toBe(true);
    expect(seqAfter(0xffffffff, 0)).toBe(false);
    const stream = new InputStream();
    stream.offer([frame(0xffffffff), frame(0)]);
    expect([stream.next()?.seq, stream.next()?.seq]).toEqual([0xffffffff, 0]);
    stream.offer([frame(5000)]);
    stream.next();
    stream.offer([frame(1)]);
    expect(stream.next()?.seq).toBe(1);
  });
});

describe('input steps: a lossy, jittery network changes nothing', () => {
  /** Runs 600 input steps of a walk whose direction changes every 8 steps; returns the end position. */
  function walk(lossRate: number, jitterSteps: number, seed: number) {
    const sim = createSimulation({ seed: 3, botCount: 0, scoreLimit: 1e9 });
    sim.addPlayer('p', 'p', TEAM_DECLA);
    const stream = sim.inputsOf('p')!;
    const every = ticksPerInput(sim.options.stepHz);
    const move = (s: number) => (Math.floor(s / 8) % 2 === 0 ? 1 : -1);
    const rng = new Rng(seed);
    // In-order delivery (a WebSocket): each message arrives `delay` input steps after it was sent.
    const inFlight: { at: number; frames: InputFrame[] }[] = [];
    let lastArrival = 0;
    const delay = 4;
    const order: number[] = [];
    const lostAt: boolean[] = [];
    for (let step = 0; step < 600; step++) {
      expect(sim.tick).toBe(step * every);
      const lost = rng.next() < lossRate;
      lostAt.push(lost);
      if (!lost) {
        lastArrival = Math.max(lastArrival, step + delay + Math.round(rng.next() * jitterSteps));
        inFlight.push({ at: lastArrival, frames: message(step, move) });
      }
      while (inFlight.length > 0 && (inFlight[0]?.at ?? 0) <= step)
        sim.queueInputs('p', inFlight.shift()?.frames ?? []);
      const before = stream.applied;
      // One input step: the simulation applies the queue's next frame on its first physics step.
      sim.advance(25);
      if (stream.applied !== before) order.push(stream.applied);
    }
    const p = sim.character('p');
    // Frames no message delivered: all three messages that carried them were lost.
    const unrecoverable = lostAt.filter((_, s) => lostAt[s] && lostAt[s + 1] && lostAt[s + 2]).length;
    return { x: p?.x ?? 0, y: p?.y ?? 0, skipped: stream.skipped, order, unrecoverable };
  }

  const inOrder = (order: number[]) => order.every((s, i) => i === 0 || s === (order[i - 1] ?? 0) + 1);
  const gaps = (order: number[]) =>
    order.reduce((n, s, i) => n + (i === 0 ? 0 : s - (order[i - 1] ?? 0) - 1), 0);

  it('10 % lost messages: every delivered frame is played once, in order, and the walk ends where it would', () => {
    const perfect = walk(0, 0, 1);
    const lossy = walk(0.1, 0, 1);
    expect(perfect.order.length).toBeGreaterThan(590);
    expect(inOrder(perfect.order)).toBe(true);
    // 3 losses in a row (0.1 %) are the only way to lose a frame; this run has a couple.
    expect(lossy.unrecoverable).toBeLessThan(5);
    expect(gaps(lossy.order)).toBe(lossy.unrecoverable);
    expect(lossy.skipped).toBe(0);
    // A loss can delay the frames after it by one input step (they then queue): a shift in time of
    // 25 ms, never a lost or repeated step. 25 ms of walking is about 15 units; a lost frame at a
    // turn walks the wrong way for it (30 units).
    expect(lossy.order.length).toBeGreaterThanOrEqual(perfect.order.length - lossy.unrecoverable - 2);
    expect(Math.hypot(lossy.x - perfect.x, lossy.y - perfect.y)).toBeLessThan(15 + 30 * lossy.unrecoverable);
  });

  it('jitter of one input step with 10 % loss still plays every delivered frame once, in order', () => {
    const jittery = walk(0.1, 1, 2);
    expect(jittery.order.length).toBeGreaterThan(590);
    expect(gaps(jittery.order)).toBe(jittery.unrecoverable + jittery.skipped);
    expect(jittery.skipped).toBeLessThan(5);
    const perfect = walk(0, 0, 2);
    expect(Math.hypot(jittery.x - perfect.x, jittery.y - perfect.y)).toBeLessThan(40);
  });

  it('at 30 % loss only frames whose three messages were all lost go missing', () => {
    const lossy = walk(0.3, 0, 4);
    expect(lossy.unrecoverable).toBeGreaterThan(0);
    expect(gaps(lossy.order)).toBe(lossy.unrecoverable);
  });

  it('would be caught without redundancy: single-frame messages lose steps under the same loss', () => {
    const stream = new InputStream();
    const rng = new Rng(1);
    const order: number[] = [];
    for (let step = 0; step < 600; step++) {
      if (rng.next() >= 0.2) stream.offer([frame(step)]);
      const f = stream.next();
      if (f) order.push(f.seq);
    }
    expect(inOrder(order)).toBe(false);
  });
});
