import { SnapshotBuffer } from '@decla-red/game-core';
import { describe, expect, it } from 'vitest';
import { STEP_KEYS } from '../mirror/state-reader.js';
import { WorldModel } from '../mirror/world-model.js';
import { emptyFrame } from './frame.js';
import { buildFrame, type FrameSource } from './frame-builder.js';

function source(killerId: string | null, alive: boolean): FrameSource {
  const buffer = new SnapshotBuffer({ stepKeys: STEP_KEYS });
  const killer = { team: 1, alive: 1, health: 100, x: 3000, y: -400, vx: 0, vy: 0, angle: 0 };
  for (const t of [0, 50, 100, 150]) buffer.push(t, new Map([['c:k', { ...killer }]]));
  return {
    buffer,
    world: new WorldModel(),
    frame: emptyFrame(),
    selfId: 'me',
    predictor: null,
    killerId,
    serverSelf: () => ({ x: 10, y: 20, alive, team: 0, health: alive ? 100 : 0 }),
  };
}

describe('frame builder', () => {
  it('follows the killer while dead (kill cam), and your own body otherwise', () => {
    const dead = source('k', false);
    // The camera snaps to a far target, then glides: after a few frames it sits on the killer.
    let frame = buildFrame(dead, 1000, 3840, 2160, { allies: [], enemies: [] }, { x: 1, y: 0 });
    for (let t = 1016; t < 1400; t += 16)
      frame = buildFrame(dead, t, 3840, 2160, { allies: [], enemies: [] }, { x: 1, y: 0 });
    expect(frame.following).toBe('k');
    expect(frame.view.x).toBeCloseTo(3000, 0);
    expect(frame.view.y).toBeCloseTo(-400, 0);

    const noKiller = buildFrame(
      source(null, false),
      1000,
      3840,
      2160,
      { allies: [], enemies: [] },
      { x: 1, y: 0 },
    );
    expect(noKiller.following).toBeNull();
    expect(noKiller.view.x).toBeCloseTo(10, 0);
  });
});
