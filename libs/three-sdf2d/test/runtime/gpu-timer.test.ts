import { describe, expect, it } from 'vitest';
import { GpuTimer } from '../../src/runtime/gpu-timer.js';

const TIME_ELAPSED = 0x88bf;
const DISJOINT = 0x8fbb;
const AVAILABLE = 0x8867;
const RESULT = 0x8866;

/** Just enough of WebGL2 + EXT_disjoint_timer_query_webgl2; results become available on demand. */
function fakeGl(withExtension = true) {
  let nextId = 1;
  let active: { id: number; ns: number; ready: boolean } | null = null;
  const queries = new Map<number, { id: number; ns: number; ready: boolean }>();
  const log: string[] = [];
  const gl = {
    disjoint: false,
    lost: false,
    QUERY_RESULT_AVAILABLE: AVAILABLE,
    QUERY_RESULT: RESULT,
    getExtension: (name: string) =>
      withExtension && name === 'EXT_disjoint_timer_query_webgl2'
        ? { TIME_ELAPSED_EXT: TIME_ELAPSED, GPU_DISJOINT_EXT: DISJOINT }
        : null,
    isContextLost: () => gl.lost,
    createQuery: () => {
      const q = { id: nextId++, ns: 0, ready: false };
      queries.set(q.id, q);
      return q;
    },
    deleteQuery: (q: { id: number }) => void queries.delete(q.id),
    beginQuery: (_: number, q: { id: number; ns: number; ready: boolean }) => {
      if (active) throw new Error('a query is already active');
      active = q;
      q.ready = false; // a re-used query's old result is gone
      log.push(`begin ${q.id}`);
    },
    endQuery: () => {
      if (!active) throw new Error('no active query');
      log.push(`end ${active.id}`);
      active = null;
    },
    getParameter: (p: number) => (p === DISJOINT ? gl.disjoint : null),
    getQueryParameter: (q: { ns: number; ready: boolean }, p: number) => (p === AVAILABLE ? q.ready : q.ns),
    /** The GPU finished every ended query; each took `ms[i]` ms in order of creation. */
    finish: (...ms: number[]) => {
      let i = 0;
      for (const q of queries.values()) {
        if (!q.ready && q !== active) {
          q.ns = (ms[i++] ?? 0) * 1e6;
          q.ready = true;
        }
      }
    },
    log,
    queries,
  };
  return gl;
}

const asGl = (g: ReturnType<typeof fakeGl>) => g as unknown as WebGL2RenderingContext;

describe('GpuTimer', () => {
  it('times consecutive sections with one query at a time and reads them back later', () => {
    const gl = fakeGl();
    const t = new GpuTimer(asGl(gl), 2, 1);
    t.begin(0);
    t.begin(1); // ends section 0 first
    t.end();
    expect(gl.log).toEqual(['begin 1', 'end 1', 'begin 2', 'end 2']);
    t.poll();
    expect(t.milliseconds(0)).toBeNull(); // not available yet: no stall
    gl.finish(3, 7);
    t.poll();
    expect(t.milliseconds(0)).toBe(3);
    expect(t.milliseconds(1)).toBe(7);
  });

  it('smooths readings, drops disjoint frames and reuses queries', () => {
    const gl = fakeGl();
    const t = new GpuTimer(asGl(gl), 1, 0.5);
    for (const [ms, disjoint] of [
      [10, false],
      [20, false],
      [1000, true],
    ] as const) {
      t.begin(0);
      t.end();
      gl.finish(ms);
      gl.disjoint = disjoint;
      t.poll();
    }
    expect(t.milliseconds(0)).toBe(15);
    expect(gl.queries.size).toBe(1);
  });

  it('is unavailable without the extension and reports null', () => {
    const gl = fakeGl(false);
    const t = new GpuTimer(asGl(gl), 2);
    t.begin(0);
    t.end();
    t.poll();
    expect(t.available).toBe(false);
    expect(t.milliseconds(0)).toBeNull();
    expect(gl.log).toEqual([]);
  });
});
