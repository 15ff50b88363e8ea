import { describe, expect, it } from 'vitest';
import { angleDelta, type Sample, SnapshotBuffer } from '../src/interpolation/snapshot-buffer.js';

const one = (x: number, y = 0, angle = 0) => new Map<string, Sample>([['a', { x, y, angle }]]);

describe('SnapshotBuffer', () => {
  it('draws entities 100 ms in the past, interpolated between patches', () => {
    const buffer = new SnapshotBuffer();
    buffer.push(0, one(0));
    buffer.push(50, one(100));
    buffer.push(100, one(200));
    const out = buffer.sample(175, new Map());
    expect(out.get('a')?.['x']).toBeCloseTo(150, 5);
  });

  it('smooths arrival jitter: a late patch does not make motion stutter', () => {
    const smooth = new SnapshotBuffer();
    const arrivals = [0, 50, 130, 150, 200, 250, 300];
    arrivals.forEach((t, i) => {
      smooth.push(t, one(i * 100));
    });
    // Sample each 10 ms and check speed stays near 2 units/ms (100 per 50 ms) through the late patch.
    let previous = smooth.sample(200, new Map()).get('a')?.['x'] ?? 0;
    for (let t = 210; t <= 380; t += 10) {
      const x = smooth.sample(t, new Map()).get('a')?.['x'] ?? 0;
      expect(x - previous).toBeGreaterThan(10);
      expect(x - previous).toBeLessThan(35);
      previous = x;
    }
  });

  it('extrapolates a little past the newest patch, then holds', () => {
    const buffer = new SnapshotBuffer({ maxExtrapolateMs: 100 });
    buffer.push(0, one(0));
    buffer.push(50, one(100));
    expect(buffer.sample(200, new Map()).get('a')?.['x']).toBeCloseTo(200, 5);
    expect(buffer.sample(1000, new Map()).get('a')?.['x']).toBeCloseTo(300, 5);
  });

  it('blends angles along the short arc and does not blend teleports', () => {
    const buffer = new SnapshotBuffer({ delayMs: 0 });
    buffer.push(0, one(0, 0, Math.PI - 0.1));
    buffer.push(50, one(10, 0, -Math.PI + 0.1));
    buffer.push(100, one(1010, 0, 0));
    const mid = buffer.sample(25, new Map()).get('a');
    expect(Math.abs(angleDelta(mid?.['angle'] ?? 0, Math.PI))).toBeLessThan(1e-9);
    expect(buffer.sample(75, new Map()).get('a')?.['x']).toBe(1010);
  });

  it('adds entities with the patch that brings them and drops vanished ones', () => {
    const buffer = new SnapshotBuffer({ delayMs: 0 });
    buffer.push(0, one(0));
    buffer.push(50, new Map([['b', { x: 5 }]]));
    const out = buffer.sample(40, new Map());
    expect([...out.keys()]).toEqual(['b']);
  });

  it('tells the server tick it draws, interpolated with the entities (for lag compensation)', () => {
    const buffer = new SnapshotBuffer();
    expect(buffer.tickAt(0)).toBeNaN();
    buffer.push(0, one(0), 1000);
    buffer.push(50, one(100), 1010);
    buffer.push(100, one(200), 1020);
    // Drawn 100 ms in the past: at 175 the entity is halfway from the 2nd patch to the 3rd.
    expect(buffer.sample(175, new Map()).get('a')?.['x']).toBeCloseTo(150);
    expect(buffer.tickAt(175)).toBeCloseTo(1015);
    // Late patches: extrapolated as far as the entities (100 ms), then held.
    expect(buffer.tickAt(250)).toBeCloseTo(1030);
    expect(buffer.tickAt(1000)).toBeCloseTo(1040);
  });

  it('blends into one reused record per entity: no allocation per frame once an entity was seen', () => {
    const buffer = new SnapshotBuffer();
    buffer.push(0, one(0));
    buffer.push(50, one(100));
    const out = new Map<string, Sample>();
    const first = buffer.sample(120, out).get('a');
    const again = buffer.sample(130, out).get('a');
    expect(again).toBe(first);
    expect(again?.['x']).toBeCloseTo(60);
  });
});
