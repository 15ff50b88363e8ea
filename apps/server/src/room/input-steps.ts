import { type Simulation, ticksPerInput } from '@decla-red/game-core';
import type { Session } from './session.js';

/**
 * Hooks the sessions' input streams into the simulation: at the first physics step of every input
 * step (every 5 steps at 200 Hz), each connected player's next frame becomes its input. A player
 * whose frame has not arrived keeps its last input; frames that arrived together are played one
 * step each, as the client produced them. The frame's `viewTick` sets how far its shots rewind
 * their targets (lag compensation, game-core's `PoseHistory`).
 */
export function applyInputSteps(sim: Simulation, sessions: ReadonlyMap<string, Session>): void {
  const every = ticksPerInput(sim.options.stepHz);
  sim.beforeStep = (tick) => {
    if (tick % every !== 0) return;
    for (const session of sessions.values()) {
      if (!session.connected) continue;
      const frame = session.inputs.next();
      if (frame === null) continue;
      sim.setInput(session.id, {
        move: { x: frame.moveX, y: frame.moveY },
        aim: { x: frame.aimX, y: frame.aimY },
        shoot: frame.shoot,
        // The claim counts only within the server's own latency window (latency-estimate.ts).
        viewTick: session.latency.acceptViewTick(frame.viewTick, sim.tick, sim.options.stepHz),
        shot: frame.shot,
      });
    }
  };
}
