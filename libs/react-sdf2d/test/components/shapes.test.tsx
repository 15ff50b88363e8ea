import { useRef } from 'react';
import { Color, Vector2 } from 'three';
import {
  CircleLight as CircleLightSource,
  Circle as CircleShape,
  DirectionalLight as DirectionalLightSource,
  defineLight,
  defineShape,
  Flashlight as FlashlightSource,
  Light,
  LightReach,
  LineLight as LineLightSource,
  type Polygon as PolygonShape,
  ReachWindow,
  type Relief,
  Shape,
  SpotLight as SpotLightSource,
} from 'three-sdf2d';
import { afterEach, beforeEach, describe, expect, test } from 'vitest';
import * as api from '../../src/index.js';
import {
  Circle,
  CircleLight,
  createSdfComponent,
  DirectionalLight,
  Flashlight,
  LineLight,
  Polygon,
  SdfLayer,
  SpotLight,
} from '../../src/index.js';
import { Capture, create, newProbe, recordRenders } from './harness.js';

interface Refs {
  handle: CircleShape | null;
}

function Animated({ label, refs }: { label: string; refs: Refs }) {
  const ref = useRef<CircleShape>(null);
  refs.handle = ref.current ?? refs.handle;
  return <Circle ref={ref} center={[0, 0]} radius={3} visible={label !== 'hidden'} />;
}

let renders: ReturnType<typeof recordRenders>;
beforeEach(() => {
  renders = recordRenders();
});
afterEach(() => renders.restore());

describe('built-in components', () => {
  test('mount adds a drawable with the props, re-render mutates the same objects, unmount removes', async () => {
    const probe = newProbe();
    const scene = (radius: number, show = true) => (
      <SdfLayer>
        {show && <Circle center={[10, 20]} radius={radius} color="#ff0000" />}
        <Capture probe={probe} />
      </SdfLayer>
    );
    const r = await create(scene(5));
    const sdf = probe.layer!.sdf;
    expect(sdf.shapes.size).toBe(1);
    const circle = [...sdf.shapes][0] as CircleShape;
    expect(circle).toBeInstanceOf(CircleShape);
    expect([circle.center.x, circle.center.y, circle.radius]).toEqual([10, 20, 5]);
    expect(circle.color.getHex()).toBe(new Color('#ff0000').getHex());
    const { center, color } = circle;

    await r.update(scene(8));
    expect([...sdf.shapes][0]).toBe(circle);
    expect(circle.radius).toBe(8);
    expect(circle.center).toBe(center); // mutated in place, never replaced
    expect(circle.color).toBe(color);

    await r.update(scene(8, false));
    expect(sdf.shapes.size).toBe(0);
    await r.unmount();
  });

  test('ref gives the drawable; an animation through it survives re-renders with unchanged props', async () => {
    const refs: Refs = { handle: null };
    const probe = newProbe();
    const r = await create(
      <SdfLayer>
        <Animated label="a" refs={refs} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    await r.update(
      <SdfLayer>
        <Animated label="b" refs={refs} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const circle = [...probe.layer!.sdf.shapes][0] as CircleShape;
    expect(refs.handle).toBe(circle);
    circle.center.set(50, 60); // what a useFrame animation does
    await r.update(
      <SdfLayer>
        <Animated label="hidden" refs={refs} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    expect(circle.center.toArray()).toEqual([50, 60]);
    expect(circle.visible).toBe(false);
    await r.unmount();
  });

  test('lights go to the light set with their fields', async () => {
    const probe = newProbe();
    const r = await create(
      <SdfLayer>
        <CircleLight center={[1, 2]} color={0x00ff00} intensity={3} />
        <Flashlight center={{ x: 4, y: 5 }} direction={[0, -1]} startCutoff={7} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const lights = [...probe.layer!.sdf.lights];
    const circle = lights.find((l) => l instanceof CircleLightSource)!;
    const flash = lights.find((l) => l instanceof FlashlightSource) as FlashlightSource;
    expect([circle.center.toArray(), circle.color.getHex(), circle.intensity]).toEqual([[1, 2], 0x00ff00, 3]);
    expect([flash.center.toArray(), flash.direction.toArray(), flash.startCutoff]).toEqual([
      [4, 5],
      [0, -1],
      7,
    ]);
    await r.unmount();
  });

  test('spot, directional and line lights take their fields, range and castShadows as props', async () => {
    const probe = newProbe();
    const scene = (range: number) => (
      <SdfLayer>
        <SpotLight center={[1, 2]} direction={[0, 1]} angle={0.4} penumbra={0.5} range={range} height={50} />
        <DirectionalLight direction={[1, -1]} shadowDistance={120} castShadows={false} />
        <LineLight center={[0, 0]} to={[50, 0]} radius={3} color="hotpink" />
        <Capture probe={probe} />
      </SdfLayer>
    );
    const r = await create(scene(90));
    const lights = [...probe.layer!.sdf.lights];
    const spot = lights.find((l) => l instanceof SpotLightSource) as SpotLightSource;
    const sun = lights.find((l) => l instanceof DirectionalLightSource) as DirectionalLightSource;
    const line = lights.find((l) => l instanceof LineLightSource) as LineLightSource;
    expect([spot.direction.toArray(), spot.angle, spot.penumbra, spot.range, spot.height]).toEqual([
      [0, 1],
      0.4,
      0.5,
      90,
      50,
    ]);
    expect([sun.direction.toArray(), sun.shadowDistance, sun.castShadows]).toEqual([[1, -1], 120, false]);
    expect([line.to.toArray(), line.radius, line.color.getHexString()]).toEqual([[50, 0], 3, 'ff69b4']);
    // The range bounds what the renderer bins and draws: 90 lies beyond this light's falloff reach
    // (~80), which stays; a nearer range becomes the reach, in its own window.
    const reach = new LightReach();
    spot.descriptor.reach(spot, reach);
    expect(reach.window).toBe(ReachWindow.Falloff);
    const falloff = reach.radius;
    expect(falloff).toBeLessThan(90);
    // A new range prop updates the same light in place, and its reach follows; 0 is the falloff's.
    await r.update(scene(40));
    expect([...probe.layer!.sdf.lights]).toContain(spot);
    spot.descriptor.reach(spot, reach);
    expect([spot.range, reach.radius, reach.window]).toEqual([40, 40, ReachWindow.Range]);
    await r.update(scene(0));
    spot.descriptor.reach(spot, reach);
    expect([reach.radius, reach.window]).toEqual([falloff, ReachWindow.Falloff]);
    await r.unmount();
  });

  test('relief and height are props: relief none by default, dome or bevel, updated in place', async () => {
    const probe = newProbe();
    const scene = (relief?: Relief) => (
      <SdfLayer>
        <Circle center={[0, 0]} radius={10} height={12} {...(relief ? { relief } : {})} />
        <Capture probe={probe} />
      </SdfLayer>
    );
    const r = await create(scene());
    const circle = [...probe.layer!.sdf.shapes][0] as CircleShape;
    expect(circle.relief).toBe('none');
    await r.update(scene('dome'));
    expect(circle.relief).toBe('dome');
    await r.update(scene({ kind: 'bevel', width: 3 }));
    expect(circle.relief).toEqual({ kind: 'bevel', width: 3 });
    expect(circle.height).toBe(12);
    expect([...probe.layer!.sdf.shapes][0]).toBe(circle);
    await r.unmount();
  });

  test('polygon vertices move in place; a new vertex count swaps in a new drawable', async () => {
    const probe = newProbe();
    const scene = (vertices: [number, number][]) => (
      <SdfLayer>
        <Polygon vertices={vertices} color="white" />
        <Capture probe={probe} />
      </SdfLayer>
    );
    const r = await create(
      scene([
        [0, 0],
        [10, 0],
        [0, 10],
      ]),
    );
    const sdf = probe.layer!.sdf;
    const triangle = [...sdf.shapes][0] as PolygonShape;
    const first = triangle.vertices[0];
    await r.update(
      scene([
        [1, 1],
        [10, 0],
        [0, 10],
      ]),
    );
    expect([...sdf.shapes][0]).toBe(triangle);
    expect(triangle.vertices[0]).toBe(first);
    expect(first!.toArray()).toEqual([1, 1]);
    await r.update(
      scene([
        [0, 0],
        [10, 0],
        [10, 10],
        [0, 10],
      ]),
    );
    expect(sdf.shapes.size).toBe(1);
    const square = [...sdf.shapes][0] as PolygonShape;
    expect(square).not.toBe(triangle);
    expect(square.vertices.length).toBe(4);
    await r.unmount();
  });

  test('a shape outside a layer fails with a message naming the fix', async () => {
    await expect(create(<Circle radius={1} />)).rejects.toThrow(
      /react-sdf2d: Circle must be used inside <SdfScene>/,
    );
  });

  test('every built-in shape and light class of three-sdf2d has a component', async () => {
    const core = await import('three-sdf2d');
    const classes = Object.entries(core).filter(
      ([name, value]) =>
        typeof value === 'function' &&
        (value.prototype instanceof Shape || value.prototype instanceof Light) &&
        name !== 'Shape' &&
        name !== 'Light',
    );
    expect(classes.length).toBeGreaterThanOrEqual(13);
    for (const [name] of classes) expect(api, `react-sdf2d exports <${name}>`).toHaveProperty(name);
  });
});

describe('createSdfComponent', () => {
  const ringType = defineShape<Ring>({
    name: 'ring',
    properties: { center: 'position', radius: 'float', width: 'float' },
    glsl: 'float sdf(vec2 p, vec2 c, float r, float w) { return abs(length(p - c) - r) - w; }',
    lowerBound: (s, p) => Math.abs(p.distanceTo(s.center) - s.radius) - s.width,
  });
  class Ring extends Shape {
    readonly descriptor = ringType;
    center = new Vector2();
    radius = 10;
    width = 1;
  }
  const spotType = defineLight({
    name: 'spot',
    properties: { center: 'position', color: 'color', reach: 'float' },
    glsl: 'vec3 light(vec2 p, vec2 c, vec3 color, float r) { return color * smoothstep(r, 0.0, length(p - c)); }',
  });
  class Spot extends Light {
    readonly descriptor = spotType;
    reach = 5;
    constructor() {
      super(new Vector2(), new Color(1, 1, 1), 1);
    }
  }
  const SdfRing = createSdfComponent(Ring);
  const SdfSpot = createSdfComponent(Spot);

  test('user-defined shapes and lights become components with their own fields as props', async () => {
    const probe = newProbe();
    const r = await create(
      <SdfLayer rendererOptions={{ lights: [spotType] }}>
        <SdfRing center={[3, 4]} radius={20} width={2} color="blue" />
        <SdfSpot center={[0, 1]} reach={30} />
        <Capture probe={probe} />
      </SdfLayer>,
    );
    const sdf = probe.layer!.sdf;
    const ring = [...sdf.shapes][0] as Ring;
    const spot = [...sdf.lights][0] as Spot;
    expect(ring).toBeInstanceOf(Ring);
    expect([ring.center.toArray(), ring.radius, ring.width]).toEqual([[3, 4], 20, 2]);
    expect(spot).toBeInstanceOf(Spot);
    expect(spot.reach).toBe(30);
    expect(SdfRing.displayName).toBe('Ring');
    await r.unmount();
  });
});
