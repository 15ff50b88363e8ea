import type { ReactNode } from 'react';
import type { SdfInsights } from 'three-sdf2d';
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import {
  Circle,
  SdfLayer,
  type SdfQualityCallbacks,
  SdfQualityMonitor,
  type SdfQualityState,
  useSdfInsights,
  useSdfQuality,
  useSdfRenderer,
} from '../../src/index.js';
import { act, Capture, create, newProbe, recordRenders } from './harness.js';

let renders: ReturnType<typeof recordRenders>;
beforeEach(() => {
  renders = recordRenders();
});
afterEach(() => renders.restore());

interface Seen {
  quality: SdfQualityState[];
  insights: SdfInsights | null;
  renders: number;
}

function Quality({ seen, callbacks }: { seen: Seen; callbacks: SdfQualityCallbacks }): ReactNode {
  seen.quality.push(useSdfQuality(callbacks));
  seen.renders += 1;
  return null;
}

function Insights({ seen }: { seen: Seen }): ReactNode {
  seen.insights = useSdfInsights(20);
  return null;
}

function RendererName({ seen }: { seen: { name: string } }): ReactNode {
  seen.name = useSdfRenderer().constructor.name;
  return null;
}

describe('useSdfQuality', () => {
  test('reports changes like PerformanceMonitor: onDecline / onIncline / onChange and the new level', async () => {
    const calls: string[] = [];
    const callbacks: SdfQualityCallbacks = {
      onIncline: (c) => calls.push(`incline ${c.previousLevel}→${c.level}`),
      onDecline: (c) => calls.push(`decline ${c.previousLevel}→${c.level}`),
      onChange: (c) => calls.push(`change ${c.reason}`),
    };
    const seen: Seen = { quality: [], insights: null, renders: 0 };
    const probe = newProbe();
    const r = await create(
      <SdfLayer>
        <Quality seen={seen} callbacks={callbacks} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const autoscaler = probe.layer!.autoscaler!;
    const start = autoscaler.level;
    expect(seen.quality.at(-1)!.level).toBe(start);
    expect(seen.quality.at(-1)!.autoscaler).toBe(autoscaler);

    await act(async () => autoscaler.setLevel(start - 1));
    await act(async () => autoscaler.setLevel(start));
    expect(calls).toEqual([
      `decline ${start}→${start - 1}`,
      'change manual',
      `incline ${start - 1}→${start}`,
      'change manual',
    ]);
    expect(seen.quality.at(-1)!.level).toBe(start);
    expect(seen.quality.at(-1)!.lastChange!.reason).toBe('manual');
    await r.unmount();
  });

  test('slow continuous frames drive the autoscaler down; the hook re-renders only on the change', async () => {
    const calls: string[] = [];
    const seen: Seen = { quality: [], insights: null, renders: 0 };
    const probe = newProbe();
    const r = await create(
      <SdfLayer>
        <Quality seen={seen} callbacks={{ onDecline: (c) => calls.push(c.reason) }} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const layer = probe.layer!;
    const start = layer.autoscaler!.level;
    const scaleBefore = layer.sdf.settings.distanceScale;
    const rendersBefore = seen.renders;
    await act(async () => {
      // 10 fps for two seconds: far below the 30 fps target.
      for (let t = 0; t <= 2000; t += 100) layer.recordFrame(t, true);
    });
    expect(calls[0]).toBe('too-slow');
    expect(layer.autoscaler!.level).toBeLessThan(start);
    expect(layer.sdf.settings.distanceScale).toBeLessThan(scaleBefore); // the scales reached the renderer
    // 21 frames, at most one render per change (React may batch them), none per frame.
    expect(seen.renders - rendersBefore).toBeGreaterThanOrEqual(1);
    expect(seen.renders - rendersBefore).toBeLessThanOrEqual(calls.length);
    await r.unmount();
  });

  test('on-demand frames never count as slow', async () => {
    const probe = newProbe();
    const r = await create(
      <SdfLayer>
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const layer = probe.layer!;
    const start = layer.autoscaler!.level;
    for (let t = 0; t <= 5000; t += 100) layer.recordFrame(t, false);
    expect(layer.autoscaler!.level).toBe(start);
    await r.unmount();
  });

  test('autoscale={false}: no autoscaler, the scales stay as set', async () => {
    const seen: Seen = { quality: [], insights: null, renders: 0 };
    const r = await create(
      <SdfLayer autoscale={false} settings={{ distanceScale: 0.7, lightsScale: 0.9 }}>
        <Quality seen={seen} callbacks={{}} />
      </SdfLayer>,
    );
    const last = seen.quality.at(-1)!;
    expect(last.autoscaler).toBeNull();
    expect(last.level).toBe(-1);
    expect(last.scales).toEqual({ distanceScale: 0.7, lightsScale: 0.9 });
    await r.unmount();
  });
});

test('<SdfQualityMonitor> forwards the callbacks', async () => {
  const calls: string[] = [];
  const probe = newProbe();
  const r = await create(
    <SdfLayer>
      <SdfQualityMonitor onDecline={() => calls.push('decline')} onChange={(c) => calls.push(c.reason)} />
      <Capture probe={probe} />
    </SdfLayer>,
  );
  const autoscaler = probe.layer!.autoscaler!;
  await act(async () => autoscaler.setLevel(autoscaler.level - 1));
  expect(calls).toEqual(['decline', 'manual']);
  await r.unmount();
});

describe('useSdfInsights and useSdfRenderer', () => {
  test('insights snapshot the renderer stats, scales and level at the interval', async () => {
    const seen: Seen = { quality: [], insights: null, renders: 0 };
    const probe = newProbe();
    const name = { name: '' };
    vi.useFakeTimers({ toFake: ['setInterval', 'clearInterval'] });
    const r = await create(
      <SdfLayer settings={{ lightsScale: 0.8 }} autoscale={false}>
        <Circle radius={10} />
        <Insights seen={seen} />
        <RendererName seen={name} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    expect(name.name).toBe('SdfRenderer');
    const sdf = probe.layer!.sdf;
    sdf.stats.tilesDrawn = 42; // what a render() would write
    try {
      await act(async () => {
        vi.advanceTimersByTime(25);
      });
    } finally {
      vi.useRealTimers();
    }
    expect(seen.insights!.distance.tilesDrawn).toBe(42);
    expect(seen.insights!.lights.scale).toBe(0.8);
    await r.unmount();
  });
});
