// A small React app over react-sdf2d: a standalone <SdfScene> (frameloop="demand", so a prop change
// only shows if the binding invalidates), an <SdfLayer> inside an ordinary <Canvas> under a mesh, and
// a layer that can be mounted and unmounted under StrictMode to compare renderer.info.memory.
import { Canvas, useThree } from '@react-three/fiber';
import { StrictMode, useEffect, useState } from 'react';
import { createRoot } from 'react-dom/client';
import { Circle, CircleLight, RoundedBox, SdfLayer, SdfScene } from 'react-sdf2d';
import type { WebGLRenderer } from 'three';
import type { SdfRenderer } from 'three-sdf2d';

interface Controls {
  setRadius: (radius: number) => void;
  setColor: (color: string) => void;
  setLayer: (on: boolean) => void;
}

interface PageState {
  /** Renderers created per canvas (StrictMode may create and free one extra). */
  created: Record<string, number>;
  /** SdfRenderer render events per canvas. */
  frames: Record<string, number>;
  /** info.memory + program count of the mount/unmount canvas. */
  memory: () => { geometries: number; textures: number; programs: number };
  ready: Record<string, boolean>;
}

const page: PageState = {
  created: {},
  frames: {},
  memory: () => ({ geometries: 0, textures: 0, programs: 0 }),
  ready: {},
};
const controls: Partial<Controls> = {};
Object.assign(window, { __page: page, __controls: controls });

/** Counts renderers and frames; marks the canvas ready after the first frame once shaders compiled. */
function track(name: string) {
  return (sdf: SdfRenderer) => {
    page.created[name] = (page.created[name] ?? 0) + 1;
    page.frames[name] ??= 0;
    sdf.addEventListener('render', () => {
      page.frames[name] = (page.frames[name] ?? 0) + 1;
    });
    void sdf.compile().then(() => {
      const onRender = () => {
        page.ready[name] = true;
        sdf.removeEventListener('render', onRender);
        if (['demand', 'embedded', 'texture'].every((n) => page.ready[n]))
          Object.assign(window, { __ready: true });
      };
      sdf.addEventListener('render', onRender);
      sdf.renderer.domElement.dispatchEvent(new Event('sdf-compiled'));
    });
  };
}

function Standalone() {
  const [radius, setRadius] = useState(40);
  const [color, setColor] = useState('#e04030');
  controls.setRadius = setRadius;
  controls.setColor = setColor;
  return (
    <div className="box" id="demand">
      <SdfScene
        frameloop="demand"
        background="#c8c8d0"
        ambientLight="#404048"
        view={{ center: [0, 0], height: 200 }}
        autoscale={false}
        settings={{ distanceScale: 1, tileMultiplier: 4 }}
        onCreated={track('demand')}
      >
        <Circle center={[0, 0]} radius={radius} color={color} />
        <CircleLight center={[-90, 60]} color="#ffffff" intensity={60} />
        <Invalidator />
      </SdfScene>
    </div>
  );
}

/** After async compilation the demand loop needs one more frame. */
function Invalidator() {
  const gl = useThree((s) => s.gl);
  const invalidate = useThree((s) => s.invalidate);
  useEffect(() => {
    const redraw = () => invalidate();
    gl.domElement.addEventListener('sdf-compiled', redraw);
    return () => gl.domElement.removeEventListener('sdf-compiled', redraw);
  }, [gl, invalidate]);
  return null;
}

/** The same scene in screen mode (the layer renders) and texture mode (r3f renders, SDF = background). */
function Embedded({ id, mode }: { id: string; mode: 'screen' | 'texture' }) {
  return (
    <div className="box" id={id}>
      <Canvas
        flat
        frameloop="demand"
        orthographic
        camera={{ position: [0, 0, 10], zoom: 1 }}
        dpr={1}
        gl={{ antialias: false }}
      >
        <SdfLayer
          mode={mode}
          view={{ center: [0, 0], height: 200 }}
          autoscale={false}
          settings={{ distanceScale: 1 }}
          onCreated={track(id)}
        >
          <RoundedBox center={[-60, 0]} size={[80, 80]} cornerRadius={10} color="#3050e0" />
          <CircleLight center={[-60, 80]} color="#ffffff" intensity={60} />
          <Invalidator />
        </SdfLayer>
        {/* An ordinary mesh drawn over the SDF layer, in the orthographic camera's pixel units. */}
        <mesh position={[90, 0, 0]}>
          <planeGeometry args={[60, 60]} />
          <meshBasicMaterial color="#00ff00" />
        </mesh>
      </Canvas>
    </div>
  );
}

function MemoryProbe({ onGl }: { onGl: (gl: WebGLRenderer) => void }) {
  const gl = useThree((s) => s.gl);
  useEffect(() => onGl(gl), [gl, onGl]);
  return null;
}

function Mountable() {
  const [on, setOn] = useState(false);
  controls.setLayer = setOn;
  return (
    <div className="box" id="mountable">
      <Canvas flat frameloop="always" dpr={1}>
        <MemoryProbe
          onGl={(gl) => {
            page.memory = () => ({ ...gl.info.memory, programs: gl.info.programs?.length ?? 0 });
          }}
        />
        {on && (
          <SdfLayer motionBlur={0.3} onCreated={track('mountable')}>
            <Circle center={[160, 100]} radius={30} color="#ffffff" />
            <CircleLight center={[100, 150]} color="#ffcc88" intensity={40} />
          </SdfLayer>
        )}
      </Canvas>
    </div>
  );
}

createRoot(document.getElementById('root')!).render(
  <StrictMode>
    <Standalone />
    <Embedded id="embedded" mode="screen" />
    <Embedded id="texture" mode="texture" />
    <Mountable />
  </StrictMode>,
);
