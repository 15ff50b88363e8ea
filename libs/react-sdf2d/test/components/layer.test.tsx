import { StrictMode } from 'react';
import { type OrthographicCamera, Vector3, WebGLRenderTarget } from 'three';
import { MotionBlur, type SdfRenderer } from 'three-sdf2d';
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import {
  Circle,
  SdfLayer,
  SdfLayerController,
  useDisplayToWorld,
  usePointerWorld,
  useWorldToDisplay,
} from '../../src/index.js';
import { act, Capture, create, newProbe, recordRenders } from './harness.js';

interface Converters {
  toWorld?: ReturnType<typeof useDisplayToWorld>;
  toDisplay?: ReturnType<typeof useWorldToDisplay>;
  pointer?: ReturnType<typeof usePointerWorld>;
}

function Convert({ converters }: { converters: Converters }) {
  converters.toWorld = useDisplayToWorld();
  converters.toDisplay = useWorldToDisplay();
  converters.pointer = usePointerWorld();
  return null;
}

let renders: ReturnType<typeof recordRenders>;
beforeEach(() => {
  renders = recordRenders();
});
afterEach(() => {
  renders.restore();
  vi.restoreAllMocks();
});

describe('rendering convention', () => {
  test('screen mode takes over rendering with priority 1 and draws the r3f scene over the SDF image', async () => {
    const over = vi.spyOn(SdfLayerController.prototype, 'renderSceneOver').mockImplementation(() => {});
    const probe = newProbe();
    const r = await create(
      <SdfLayer>
        <Capture probe={probe} />
      </SdfLayer>,
    );
    expect(probe.state!.internal.priority).toBe(1);
    await r.advanceFrames(3, 1 / 60);
    expect(renders.targets).toEqual([null, null, null]);
    expect(over).toHaveBeenCalledTimes(3);
    await r.unmount();
  });

  test('renderScene={false} and a custom priority', async () => {
    const over = vi.spyOn(SdfLayerController.prototype, 'renderSceneOver').mockImplementation(() => {});
    const probe = newProbe();
    const r = await create(
      <SdfLayer renderScene={false} renderPriority={3}>
        <Capture probe={probe} />
      </SdfLayer>,
    );
    expect(probe.state!.internal.subscribers.some((s) => s.priority === 3)).toBe(true);
    await r.advanceFrames(1, 1 / 60);
    expect(renders.targets).toEqual([null]);
    expect(over).not.toHaveBeenCalled();
    await r.unmount();
  });

  test('texture mode leaves rendering to r3f, draws into its target and sets it as the background', async () => {
    const probe = newProbe();
    const r = await create(
      <SdfLayer mode="texture">
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const { state, layer } = probe;
    expect(state!.internal.priority).toBe(0);
    expect(state!.scene.background).toBe(layer!.texture);
    await r.advanceFrames(1, 1 / 60);
    expect(renders.targets[0]).toBeInstanceOf(WebGLRenderTarget);
    expect((renders.targets[0] as WebGLRenderTarget).texture).toBe(layer!.texture);
    const scene = state!.scene;
    await r.unmount();
    expect(scene.background).toBeNull();
  });
});

describe('lifetime', () => {
  test('StrictMode: every renderer but the live one is disposed, exactly once', async () => {
    const dispose = vi.spyOn(SdfLayerController.prototype, 'dispose');
    const created: SdfRenderer[] = [];
    const probe = newProbe();
    const r = await create(
      <StrictMode>
        <SdfLayer onCreated={(sdf) => created.push(sdf)}>
          <Circle radius={4} />
          <Capture probe={probe} />
        </SdfLayer>
      </StrictMode>,
    );
    // The test renderer's root may or may not replay effects under StrictMode (the browser test
    // covers react-dom's real double mount); the invariant holds either way.
    expect(probe.layer!.sdf).toBe(created.at(-1));
    expect(probe.layer!.isDisposed).toBe(false);
    expect(probe.layer!.sdf.shapes.size).toBe(1);
    expect(dispose).toHaveBeenCalledTimes(created.length - 1);
    const survivor = probe.layer!;
    await r.unmount();
    expect(survivor.isDisposed).toBe(true);
    expect(dispose).toHaveBeenCalledTimes(created.length);
  });

  test('unmount → remount (what StrictMode replays) frees the first renderer and re-registers children', async () => {
    const created: SdfRenderer[] = [];
    const disposed: SdfRenderer[] = [];
    const probe = newProbe();
    const scene = (on: boolean) =>
      on ? (
        <SdfLayer onCreated={(sdf) => created.push(sdf)}>
          <Circle radius={4} />
          <Capture probe={probe} />
        </SdfLayer>
      ) : null;
    vi.spyOn(SdfLayerController.prototype, 'dispose').mockImplementation(function (this: SdfLayerController) {
      disposed.push(this.sdf);
    });
    const r = await create(scene(true));
    await r.update(scene(false));
    await r.update(scene(true));
    expect(created.length).toBe(2);
    expect(disposed).toEqual([created[0]]);
    expect(probe.layer!.sdf).toBe(created[1]);
    expect(created[1]!.shapes.size).toBe(1);
    await r.unmount();
    expect(disposed).toEqual(created);
  });

  test('the controller frees the SdfRenderer and its target once', () => {
    const probe = newProbe();
    return (async () => {
      const r = await create(
        <SdfLayer mode="texture">
          <Capture probe={probe} />
        </SdfLayer>,
      );
      const layer = probe.layer!;
      const texture = layer.texture;
      const sdfDispose = vi.spyOn(layer.sdf, 'dispose');
      const targetDispose = vi.spyOn(WebGLRenderTarget.prototype, 'dispose');
      await r.unmount();
      layer.dispose();
      expect(sdfDispose).toHaveBeenCalledTimes(1);
      // SdfRenderer frees its own targets too; count only the layer's texture target.
      const own = targetDispose.mock.contexts.filter(
        (target) => (target as WebGLRenderTarget).texture === texture,
      );
      expect(own.length).toBe(1);
    })();
  });
});

describe('props', () => {
  test('settings apply field by field, colours in place, and request a frame', async () => {
    const invalidate = vi.spyOn(SdfLayerController.prototype, 'invalidate');
    const probe = newProbe();
    const scene = (cutoff: number) => (
      <SdfLayer settings={{ lightCutoffDistance: cutoff, ambientLight: '#ff0000', tileMultiplier: 4 }}>
        <Capture probe={probe} />
      </SdfLayer>
    );
    const r = await create(scene(123));
    const settings = probe.layer!.sdf.settings;
    const ambient = settings.ambientLight;
    expect([settings.lightCutoffDistance, settings.tileMultiplier, ambient.getHex()]).toEqual([
      123, 4, 0xff0000,
    ]);
    invalidate.mockClear();
    await r.update(scene(123));
    expect(invalidate).not.toHaveBeenCalled(); // equal inline settings change nothing
    await r.update(scene(456));
    expect(settings.lightCutoffDistance).toBe(456);
    expect(settings.ambientLight).toBe(ambient);
    expect(invalidate).toHaveBeenCalled();
    await r.unmount();
  });

  test('view area and display↔world hooks follow the canvas size', async () => {
    const probe = newProbe();
    const converters: Converters = {};
    const r = await create(
      <SdfLayer view={{ center: [100, 50], height: 200 }}>
        <Capture probe={probe} />
        <Convert converters={converters} />
      </SdfLayer>,
      { width: 400, height: 200 },
    );
    const sdf = probe.layer!.sdf;
    expect(sdf.view.size.toArray()).toEqual([400, 200]);
    expect(sdf.view.bottomLeft.toArray()).toEqual([-100, -50]);
    expect(converters.toWorld!([0, 0]).toArray()).toEqual([-100, 150]); // top-left of the canvas
    expect(converters.toWorld!({ x: 200, y: 100 }).toArray()).toEqual([100, 50]);
    expect(converters.toDisplay!([300, -50]).toArray()).toEqual([400, 200]);
    probe.state!.pointer.set(0.5, -0.5); // r3f's normalised pointer: right half, lower half
    expect(converters.pointer!().toArray()).toEqual([200, 0]);
    await r.unmount();
  });
});

describe('runtime wiring', () => {
  test('context loss: frames are skipped while lost, the renderer is rebuilt and redrawn on restore', async () => {
    const probe = newProbe();
    const r = await create(
      <SdfLayer renderScene={false}>
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const layer = probe.layer!;
    const rebuild = vi.spyOn(layer.sdf, 'rebuild').mockImplementation(() => {});
    const invalidate = vi.spyOn(layer, 'invalidate');
    const canvas = probe.state!.gl.domElement;
    // The test renderer's context never loses itself: make it say so while the events say lost.
    const context = probe.state!.gl.getContext();
    let lost = false;
    vi.spyOn(context, 'isContextLost').mockImplementation(() => lost);
    expect(layer.insights.get()).not.toBeNull();
    lost = true;
    canvas.dispatchEvent(new Event('webglcontextlost', { cancelable: true }));
    await r.advanceFrames(2, 1 / 60);
    expect(renders.targets).toEqual([]);
    // useSdfInsights shows "context lost" from this null.
    expect(layer.insights.get()).toBeNull();
    lost = false;
    canvas.dispatchEvent(new Event('webglcontextrestored'));
    expect(rebuild).toHaveBeenCalledTimes(1);
    expect(invalidate).toHaveBeenCalled();
    await r.advanceFrames(1, 1 / 60);
    expect(renders.targets).toEqual([null]);
    expect(layer.insights.get()).not.toBeNull();
    await r.unmount();
  });

  test('motionBlur > 0 draws through three-sdf2d MotionBlur, which is freed on unmount', async () => {
    const blurRender = vi.spyOn(MotionBlur.prototype, 'render').mockImplementation(() => {});
    const blurDispose = vi.spyOn(MotionBlur.prototype, 'dispose');
    const scene = (motionBlur: number) => (
      <SdfLayer renderScene={false} motionBlur={motionBlur}>
        <Circle radius={3} />
      </SdfLayer>
    );
    const r = await create(scene(0));
    await r.advanceFrames(1, 1 / 60);
    expect(blurRender).not.toHaveBeenCalled();
    expect(renders.targets).toEqual([null]);
    await r.update(scene(0.4));
    await r.advanceFrames(1, 1 / 60);
    expect(blurRender).toHaveBeenCalledTimes(1);
    expect(blurRender.mock.contexts[0]).toMatchObject({ amount: 0.4 });
    await r.unmount();
    expect(blurDispose).toHaveBeenCalledTimes(1);
  });
});

describe('syncCamera', () => {
  test('frames an orthographic default camera on the view area so meshes use world coordinates', async () => {
    const probe = newProbe();
    const r = await create(
      <SdfLayer syncCamera view={{ bottomLeft: [1000, 2000], size: [400, 200] }}>
        <Capture probe={probe} />
      </SdfLayer>,
      { width: 400, height: 200, orthographic: true, camera: { position: [5, 5, 10] } },
    );
    await r.advanceFrames(1, 1 / 60);
    const camera = probe.state!.camera as OrthographicCamera;
    camera.updateMatrixWorld();
    const world = (x: number, y: number) => new Vector3(x, y, 0).project(camera).toArray().slice(0, 2);
    expect(world(1000, 2000).map((v) => Math.round(v * 1e6) / 1e6)).toEqual([-1, -1]); // bottom-left corner
    expect(world(1400, 2200).map((v) => Math.round(v * 1e6) / 1e6)).toEqual([1, 1]);
    await r.unmount();
  });
});

describe('frameloop="demand"', () => {
  test('a prop change requests a frame; an unchanged re-render does not', async () => {
    const probe = newProbe();
    const scene = (radius: number) => (
      <SdfLayer>
        <Circle radius={radius} />
        <Capture probe={probe} />
      </SdfLayer>
    );
    const r = await create(scene(1), { frameloop: 'demand' });
    const settle = () => act(() => new Promise((resolve) => setTimeout(resolve, 100)));
    await settle();
    const before = renders.targets.length;
    await r.update(scene(1));
    await settle();
    expect(renders.targets.length).toBe(before);
    await r.update(scene(2));
    await settle();
    expect(renders.targets.length).toBeGreaterThan(before);
    await r.unmount();
  });
});

describe('global illumination', () => {
  test('<SdfScene gi> turns GI on, emission props reach the shape, the autoscaler scales the cascades', async () => {
    const { SdfScene } = await import('../../src/index.js');
    const probe = newProbe();
    const shape: { current: unknown } = { current: null };
    const r = await create(
      <SdfScene embedded gi settings={{ giProbeSpacing: 3 }}>
        <Capture probe={probe} />
        <Circle
          ref={(c) => {
            shape.current = c;
          }}
          center={[0, 0]}
          radius={10}
          emission="#ff8800"
          emissionIntensity={2.5}
        />
      </SdfScene>,
    );
    const layer = probe.layer!;
    expect(layer.sdf.settings.globalIllumination).toBe(true);
    const circle = shape.current as { emission: { getHex(): number }; emissionIntensity: number };
    expect(circle.emission.getHex()).toBe(0xff8800);
    expect(circle.emissionIntensity).toBe(2.5);
    const ladder = layer.autoscaler!.ladder;
    expect(ladder[layer.autoscaler!.level]!.giProbeSpacing).toBe(3);
    expect(ladder[0]!.giProbeSpacing).toBeGreaterThan(3);
    await r.unmount();
  });

  test('switching GI on and off at run time gives the autoscaler the matching ladder', async () => {
    const { SdfScene } = await import('../../src/index.js');
    const probe = newProbe();
    const scene = (gi: boolean) => (
      <SdfScene embedded gi={gi} settings={{ giProbeSpacing: 8 }}>
        <Capture probe={probe} />
      </SdfScene>
    );
    const r = await create(scene(false));
    await r.advanceFrames(1, 1 / 60);
    const autoscaler = probe.layer!.autoscaler!;
    expect(autoscaler.ladder.every((l) => l.giProbeSpacing === undefined)).toBe(true);
    await r.update(scene(true));
    await r.advanceFrames(1, 1 / 60);
    expect(autoscaler.scales.giProbeSpacing).toBe(8);
    expect(autoscaler.ladder[0]!.giProbeSpacing).toBeGreaterThan(8);
    expect(probe.layer!.sdf.settings.giProbeSpacing).toBe(8);
    await r.update(scene(false));
    await r.advanceFrames(1, 1 / 60);
    expect(autoscaler.ladder.every((l) => l.giProbeSpacing === undefined)).toBe(true);
    await r.unmount();
  });
});
