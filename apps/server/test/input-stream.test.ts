import { INPUT_REDUNDANCY, type InputFrame, ticksPerInput } from '@decla-red/game-core';
import { afterAll, afterEach, beforeAll, describe, expect, it } from 'vitest';
import { MESSAGE_BUDGETS } from '../src/room/rate-limit.js';
import { createGameRoom, join, startTestGame, type TestGame, until } from './helpers.js';

let t: TestGame;

beforeAll(async () => {
  t = await startTestGame({ botCount: 0 });
});
afterEach(async () => t.colyseus.cleanup());
afterAll(async () => t.game.close());

/** Frame `seq`, its number written into moveX so the applied input tells which frame it was. */
const frame = (seq: number): InputFrame => ({
  seq,
  moveX: seq / 1000,
  moveY: 0,
  aimX: 1,
  aimY: 0,
  shoot: false,
});
const message = (seq: number) => ({
  frames: Array.from({ length: INPUT_REDUNDANCY }, (_, i) => seq - INPUT_REDUNDANCY + 1 + i)
    .filter((s) => s >= 0)
    .map(frame),
});

describe('input stream through the room', () => {
  it('plays every frame once, at its own input step, though every third message is lost', async () => {
    const room = await createGameRoom();
    const player = await join(t, room, { playerName: 'stream' });
    const id = player.client.sessionId;
    const every = ticksPerInput(room.sim.options.stepHz);
    // Record which frame each input step applied: after each step, read the input it left.
    const applied: { tick: number; seq: number }[] = [];
    const step = room.sim.step.bind(room.sim);
    room.sim.step = () => {
      const tick = room.sim.tick;
      const events = step();
      const moveX = room.sim.byId.get(id)?.moveX ?? 0;
      const seq = Math.round(moveX * 1000);
      if (tick % every === 0 && applied.at(-1)?.seq !== seq) applied.push({ tick, seq });
      return events;
    };
    const count = 120;
    // 40 a second like the game client; messages 2, 5, 8, … never leave.
    for (let seq = 1; seq <= count; seq++) {
      if (seq % 3 !== 2) player.client.send('input', message(seq));
      await new Promise((resolve) => setTimeout(resolve, 25));
    }
    await until(() => applied.at(-1)?.seq === count, 3000, 'the last frame applied');
    const seqs = applied.map((a) => a.seq);
    expect(seqs).toEqual(Array.from({ length: count + 1 }, (_, i) => i));
    // Each on its own input step, never two frames in one.
    for (const a of applied) expect(a.tick % every).toBe(0);
    expect(new Set(applied.map((a) => a.tick)).size).toBe(applied.length);
    const stream = room.sim.inputsOf(id)!;
    expect(stream.accepted).toBe(count + 1);
    expect(stream.duplicates).toBeGreaterThan(count / 2);
    expect(stream.skipped).toBeLessThan(5);
  });

  it('fires a predicted shot once, and its event tells the shooter the shot id and fire tick', async () => {
    const room = await createGameRoom();
    const player = await join(t, room, { playerName: 'predicts' });
    const shot = { ...frame(1), shot: 77 };
    // Repeated in three messages (redundancy): still one shot.
    player.client.send('input', { frames: [frame(0), shot] });
    player.client.send('input', { frames: [frame(0), shot, frame(2)] });
    player.client.send('input', { frames: [shot, frame(2), frame(3)] });
    await until(() => player.events.some((e) => e.type === 'shot'), 3000, 'shot event');
    await new Promise((resolve) => setTimeout(resolve, 300));
    const shots = player.events.filter((e) => e.type === 'shot');
    expect(shots).toHaveLength(1);
    expect(shots[0]).toMatchObject({ shooterId: player.client.sessionId, shotId: 77 });
    expect(typeof shots[0]?.tick).toBe('number');
  });

  it('strikes a message of more than three frames, and the budget covers the game client rate', async () => {
    expect(MESSAGE_BUDGETS.input.perSecond).toBeGreaterThanOrEqual(40);
    const room = await createGameRoom();
    const player = await join(t, room, { playerName: 'four' });
    player.client.send('input', { frames: [frame(1), frame(2), frame(3), frame(4)] });
    await until(() => player.rejected.length > 0, 3000, 'rejection');
    expect(player.rejected[0]).toEqual({ type: 'input', reason: 'frames must hold 1–3 frames' });
    expect(room.sim.inputsOf(player.client.sessionId)?.accepted).toBe(0);
  });
});
