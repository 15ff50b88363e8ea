import type { WebGLRenderer } from 'three';
import { describe, expect, it } from 'vitest';
import { ContextLossHandler } from '../../src/runtime/context-loss.js';

function fakeRenderer() {
  const canvas = new EventTarget();
  const state = { lost: false };
  const renderer = { domElement: canvas, getContext: () => ({ isContextLost: () => state.lost }) };
  const lose = () => {
    state.lost = true;
    const e = new Event('webglcontextlost', { cancelable: true });
    canvas.dispatchEvent(e);
    return e;
  };
  const restore = () => {
    state.lost = false;
    canvas.dispatchEvent(new Event('webglcontextrestored'));
  };
  return { renderer: renderer as unknown as WebGLRenderer, state, lose, restore };
}

describe('ContextLossHandler', () => {
  it('skips drawing while lost and lets the browser restore the context', () => {
    const f = fakeRenderer();
    const handler = new ContextLossHandler(f.renderer);
    let draws = 0;
    expect(handler.guard(() => ++draws)).toBe(1);
    const event = f.lose();
    expect(event.defaultPrevented).toBe(true);
    expect(handler.lost).toBe(true);
    expect(handler.guard(() => ++draws)).toBeUndefined();
    expect(draws).toBe(1);
  });

  it('swallows an error caused by a loss mid-frame, rethrows any other', () => {
    const f = fakeRenderer();
    const handler = new ContextLossHandler(f.renderer);
    expect(() =>
      handler.guard(() => {
        throw new Error('bug');
      }),
    ).toThrow('bug');
    expect(
      handler.guard(() => {
        f.state.lost = true; // the context went away during this draw
        throw new Error('INVALID_OPERATION');
      }),
    ).toBeUndefined();
  });

  it('rebuilds and recompiles registered objects on restore, hiding failed compiles', async () => {
    const f = fakeRenderer();
    const log: string[] = [];
    const handler = new ContextLossHandler(f.renderer).add(
      { rebuild: () => log.push('rebuild a'), compile: () => Promise.reject(new Error('lost again')) },
      { rebuild: () => log.push('rebuild b') },
    );
    const restored: Array<Promise<void>> = [];
    handler.addEventListener('restored', (e) => restored.push(e.compiled));
    f.lose();
    f.restore();
    expect(log).toEqual(['rebuild a', 'rebuild b']);
    expect(handler.lost).toBe(false);
    expect(handler.restoreCount).toBe(1);
    await expect(restored[0]).resolves.toBeUndefined();
    handler.dispose();
    f.lose();
    f.restore();
    expect(log).toHaveLength(2); // no longer listening
  });
});
