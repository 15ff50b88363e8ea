import { useFrame } from '@react-three/fiber';
import { StrictMode, useRef, useState } from 'react';
import { createRoot } from 'react-dom/client';
import {
  CircleLight,
  Flashlight,
  MetaCircle,
  RoundedBox,
  SdfScene,
  usePointerWorld,
  useSdfQuality,
} from 'react-sdf2d';
import { Vector2 } from 'three';
import type { CircleLight as CircleLightSource, MetaCircle as MetaCircleShape } from 'three-sdf2d';

const scratch = new Vector2();

/** A light that follows the pointer: mutated through its ref in useFrame, React never re-renders. */
function PointerLight() {
  const light = useRef<CircleLightSource>(null);
  const pointerWorld = usePointerWorld();
  useFrame(() => {
    light.current?.center.copy(pointerWorld(scratch));
  });
  return <CircleLight ref={light} center={[0, 150]} color="#ffd9a0" intensity={120} />;
}

/** A metaball swinging left and right; it melts into the other MetaCircle. */
function Swing() {
  const blob = useRef<MetaCircleShape>(null);
  useFrame(({ clock }) => {
    blob.current?.center.set(Math.sin(clock.elapsedTime) * 90, 10);
  });
  return <MetaCircle ref={blob} radius={28} color="#4069a5" />;
}

/** Logs what the quality autoscaler does (drei's PerformanceMonitor in spirit). */
function QualityLog() {
  useSdfQuality({
    onDecline: ({ scales }) => console.info('quality down', scales),
    onIncline: ({ scales }) => console.info('quality up', scales),
  });
  return null;
}

function App() {
  const [big, setBig] = useState(false);
  return (
    <SdfScene
      view={{ center: [0, 0], height: 400 }}
      background="#d8d0e0"
      ambientLight="#403848"
      canvas={{ style: { width: 480, height: 320 }, onClick: () => setBig((b) => !b) }}
    >
      {/* Props change the drawable in place: click to grow the red ball. */}
      <MetaCircle center={[0, 0]} radius={big ? 70 : 40} color="#d15652" />
      <Swing />
      <RoundedBox center={[0, -130]} size={[320, 30]} cornerRadius={12} color="#52a540" />
      <Flashlight center={[-220, 170]} direction={[1, -0.7]} color="#a0c0ff" intensity={200} />
      <PointerLight />
      <QualityLog />
    </SdfScene>
  );
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <App />
  </StrictMode>,
);
