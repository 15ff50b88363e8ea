import { describe, expect, it } from 'vitest';
import { emptyFrame, type FrameState } from '../frame/frame.js';
import { SceneIndex } from './scene-index.js';

const frameWith = (characters: string[], lamps: string[]): FrameState => {
  const frame = emptyFrame();
  for (const id of characters) frame.characters.push({ id } as FrameState['characters'][number]);
  for (const id of lamps) frame.lamps.push({ id } as FrameState['lamps'][number]);
  return frame;
};

describe('SceneIndex', () => {
  it('keeps its id lists (no new arrays, no re-render) while the ids stay the same', () => {
    const index = new SceneIndex();
    let renders = 0;
    index.subscribe(() => renders++);
    index.update(frameWith(['b', 'a'], ['l1']));
    expect(renders).toBe(1);
    const { characters, lamps, planets } = index;
    expect(characters).toEqual(['a', 'b']);
    // Same ids in another order, then again: the same arrays, no listener call.
    index.update(frameWith(['a', 'b'], ['l1']));
    index.update(frameWith(['b', 'a'], ['l1']));
    expect(renders).toBe(1);
    expect(index.characters).toBe(characters);
    expect(index.lamps).toBe(lamps);
    expect(index.planets).toBe(planets);
    index.update(frameWith(['a', 'c'], ['l1']));
    expect(renders).toBe(2);
    expect(index.characters).toEqual(['a', 'c']);
  });

  it('looks lamps up by id (the scene reads them so, not by a search per lamp)', () => {
    const index = new SceneIndex();
    const frame = frameWith([], ['l1', 'l2']);
    index.update(frame);
    expect(index.lampById.get('l2')).toBe(frame.lamps[1]);
  });
});
