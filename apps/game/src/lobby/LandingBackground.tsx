import { useFrame } from '@react-three/fiber';
import { useRef } from 'react';
import { CircleLight, MetaCircle, SdfScene } from 'react-sdf2d';
import type { CircleLight as CircleLightShape, MetaCircle as MetaCircleShape } from 'three-sdf2d';
import { NEUTRAL_RGB, TEAM_RGB } from '../world/palette.js';

const css = (rgb: readonly number[]) => `rgb(${rgb[0]}, ${rgb[1]}, ${rgb[2]})`;

/** Blobs drifting on Lissajous paths; `phase` keeps them apart. */
const BLOBS = [
  { rgb: TEAM_RGB[0], r: 120, ax: 500, ay: 260, fx: 0.11, fy: 0.07, phase: 0 },
  { rgb: TEAM_RGB[1], r: 100, ax: 450, ay: 300, fx: 0.09, fy: 0.13, phase: 2 },
  { rgb: NEUTRAL_RGB, r: 160, ax: 300, ay: 200, fx: 0.05, fy: 0.08, phase: 4 },
  { rgb: TEAM_RGB[0], r: 60, ax: 600, ay: 150, fx: 0.15, fy: 0.1, phase: 1 },
  { rgb: TEAM_RGB[1], r: 70, ax: 550, ay: 320, fx: 0.07, fy: 0.12, phase: 3 },
];

/** Moves the blobs and lights through refs every frame; reports the first drawn frame. */
function Drift({ still, onFirstFrame }: { still: boolean; onFirstFrame?: () => void }) {
  const blobs = useRef<(MetaCircleShape | null)[]>([]);
  const warm = useRef<CircleLightShape>(null);
  const cool = useRef<CircleLightShape>(null);
  const frames = useRef(0);
  useFrame(({ clock }) => {
    const t = still ? 0 : clock.elapsedTime;
    BLOBS.forEach((b, i) => {
      blobs.current[i]?.center.set(
        b.ax * Math.sin(t * b.fx * 6 + b.phase),
        b.ay * Math.cos(t * b.fy * 6 + b.phase),
      );
    });
    warm.current?.center.set(600 * Math.cos(t * 0.3), 400 * Math.sin(t * 0.4));
    cool.current?.center.set(-500 * Math.cos(t * 0.25), 350 * Math.sin(t * 0.35 + 1));
    // This runs before the layer draws: the second call means one frame is on screen.
    frames.current++;
    if (frames.current === 2) onFirstFrame?.();
  }, -1);
  return (
    <>
      {BLOBS.map((b, i) => (
        <MetaCircle
          key={i}
          ref={(shape) => {
            blobs.current[i] = shape;
          }}
          radius={b.r}
          color={css(b.rgb)}
        />
      ))}
      <CircleLight ref={warm} color="#ffcc99" intensity={600} />
      <CircleLight ref={cool} color="#8099ff" intensity={500} />
    </>
  );
}

/**
 * The landing page's animated SDF background (react-sdf2d): team-coloured metaballs merging and
 * parting under two wandering lights. `?still` in the URL freezes it (screenshots).
 */
export function LandingBackground({ onFirstFrame }: { onFirstFrame?: () => void }) {
  const still = typeof window !== 'undefined' && new URLSearchParams(window.location.search).has('still');
  return (
    <div className="landing-background" data-testid="landing-background">
      <SdfScene
        view={{ center: [0, 0], area: 2000 * 1125 }}
        background="rgb(150, 90, 120)"
        ambientLight="rgb(115, 97, 128)"
        settings={{ distanceScale: 0.35, lightsScale: 0.5 }}
      >
        <Drift still={still} {...(onFirstFrame ? { onFirstFrame } : {})} />
      </SdfScene>
    </div>
  );
}
