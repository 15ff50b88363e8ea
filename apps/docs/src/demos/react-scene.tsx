import { useFrame } from '@react-three/fiber';
import { useRef } from 'react';
import { createRoot } from 'react-dom/client';
import { Circle, CircleLight, Flashlight, Hexagon, MetaCircle, SdfScene, useSdfRenderer } from 'react-sdf2d';
import type {
  CircleLight as CircleLightSource,
  Flashlight as FlashlightSource,
  MetaCircle as MetaBall,
} from 'three-sdf2d';
import type { DemoHost } from './types.js';

// The same renderer through react-sdf2d: shapes and lights are JSX. Animated objects are reached
// through refs and mutated in useFrame, so React does not re-render 60 times a second.

const RING = Array.from({ length: 10 }, (_, i) => {
  const a = (i / 10) * Math.PI * 2;
  return { key: i, center: [Math.cos(a) * 260, Math.sin(a) * 160] as [number, number] };
});

function Moving() {
  const light = useRef<CircleLightSource>(null);
  const beam = useRef<FlashlightSource>(null);
  const red = useRef<MetaBall>(null);
  const blue = useRef<MetaBall>(null);
  useFrame(({ clock }) => {
    const t = clock.elapsedTime;
    light.current?.center.set(Math.cos(t * 0.6) * 180, Math.sin(t * 0.9) * 110);
    beam.current?.direction.set(Math.cos(t * 0.5), Math.sin(t * 0.5));
    red.current?.center.set(-60 + 40 * Math.sin(t), 0);
    blue.current?.center.set(60 - 40 * Math.sin(t), 10 * Math.cos(t * 2));
  });
  return (
    <>
      <CircleLight ref={light} color="#ffd9a0" intensity={120} />
      <Flashlight ref={beam} center={[0, 0]} color="#9fd0ff" intensity={300} startCutoff={30} />
      <MetaCircle ref={red} radius={36} color="#d15652" />
      <MetaCircle ref={blue} radius={30} color="#4069a5" />
    </>
  );
}

/** Tells the docs page a frame is on screen (runs after the layer's render at priority 1). */
function FrameReporter({ drawn }: { drawn: DemoHost['drawn'] }) {
  const sdf = useSdfRenderer();
  useFrame(() => drawn(sdf.stats), 2);
  return null;
}

export default function reactScene({ container, width, height, drawn }: DemoHost): () => void {
  const root = createRoot(container);
  root.render(
    <SdfScene
      view={{ center: [0, 0], height: 420 }}
      background="#d8d4e8"
      ambientLight="#302840"
      canvas={{ style: { width, height } }}
    >
      {RING.map(({ key, center }) => (
        <Hexagon key={key} center={center} radius={22} color="#52a540" />
      ))}
      <Circle center={[0, -150]} radius={14} color="#eeeeee" />
      <Moving />
      <FrameReporter drawn={drawn} />
    </SdfScene>,
  );
  return () => root.unmount();
}
