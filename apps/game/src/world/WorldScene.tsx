import { FAIR_VIEW_AREA, LAMP_RADIUS, planetOutline } from '@decla-red/game-core';
import { useFrame } from '@react-three/fiber';
import { memo, useMemo, useRef, useSyncExternalStore } from 'react';
import { Circle, CircleLight, MetaCircle, Polygon, SdfScene, useSdfLayerController } from 'react-sdf2d';
import { Color, SRGBColorSpace, Vector2 } from 'three';
import type {
  CircleLight as CircleLightShape,
  MetaCircle as MetaCircleShape,
  Polygon as PolygonShape,
} from 'three-sdf2d';
import type { FrameState } from '../frame/frame.js';
import { ownershipColor, TEAM_CSS } from './palette.js';
import { GlowingProjectiles, Projectiles } from './projectile-drawables.js';
import type { SceneIndex } from './scene-index.js';

/** Outline segments per planet: one GPU polygon type for all planets, close to the collision shape. */
const PLANET_SEGMENTS = 28;
/** Light reach (three-sdf2d intensity, world units) per unit of a lamp's intensity. */
const LAMP_REACH = 180;
/** GI mode: cascade-0 probe spacing in pixels (see the settings below). */
const GI_PROBE_SPACING = 8;
/**
 * GI mode: a lamp is a glowing disc twice its game radius (two probe spacings at the fair view:
 * emitters smaller than the probe spacing light their surroundings in blocks), with this
 * radiance per unit of lamp intensity.
 */
const GI_LAMP_RADIUS = 2 * LAMP_RADIUS;
const LAMP_EMISSION = 4;

const scratch = new Color();
const srgb = (rgb: readonly number[]) =>
  scratch.setRGB(rgb[0]! / 255, rgb[1]! / 255, rgb[2]! / 255, SRGBColorSpace);

function useIds(index: SceneIndex, pick: (i: SceneIndex) => readonly string[]): readonly string[] {
  return useSyncExternalStore(index.subscribe, () => pick(index));
}

/** A planet: its exact collision outline, tinted by ownership every frame through the ref. */
const Planet = memo(function Planet({ id, index }: { id: string; index: SceneIndex }) {
  const ref = useRef<PolygonShape>(null);
  const vertices = useMemo(() => {
    const p = index.planetById.get(id);
    return p ? planetOutline(p.shape, PLANET_SEGMENTS).map((v) => new Vector2(v.x, v.y)) : [];
  }, [id, index]);
  useFrame(() => {
    const p = index.planetById.get(id);
    if (p && ref.current) ref.current.color.copy(srgb(ownershipColor(p.ownership)));
  }, -1);
  if (vertices.length < 3) return null;
  return (
    <Polygon
      ref={ref}
      vertices={vertices}
      color={srgb(ownershipColor(index.planetById.get(id)?.ownership ?? 0.5)).getHex(SRGBColorSpace)}
    />
  );
});

/** A character: three smooth-unioned circles (head, feet) and a faint team light above the head. */
const Character = memo(function Character({ id, index }: { id: string; index: SceneIndex }) {
  const head = useRef<MetaCircleShape>(null);
  const left = useRef<MetaCircleShape>(null);
  const right = useRef<MetaCircleShape>(null);
  const glow = useRef<CircleLightShape>(null);
  const team = index.characterById.get(id)?.team === 1 ? 1 : 0;
  useFrame(() => {
    const c = index.characterById.get(id);
    if (!c) return;
    const parts = [head.current, left.current, right.current];
    for (let i = 0; i < 3; i++) {
      const shape = parts[i];
      const circle = c.circles[i];
      if (!shape || !circle) continue;
      shape.center.set(circle.x, circle.y);
      shape.radius = circle.r;
    }
    const h = c.circles[0];
    glow.current?.center.set(h.x + (h.x - c.x) * 0.6, h.y + (h.y - c.y) * 0.6);
  }, -1);
  return (
    <>
      <MetaCircle ref={head} radius={50} color={TEAM_CSS[team]} />
      <MetaCircle ref={left} radius={20} color={TEAM_CSS[team]} />
      <MetaCircle ref={right} radius={20} color={TEAM_CSS[team]} />
      <CircleLight ref={glow} color={TEAM_CSS[team]} intensity={90} />
    </>
  );
});

/** Runs the game's per-frame work before the layer renders and keeps the view on the camera. */
function FrameDriver({
  onFrame,
}: {
  onFrame(now: number, size: { width: number; height: number }): FrameState | null;
}) {
  const controller = useSdfLayerController();
  useFrame((state) => {
    const frame = onFrame(performance.now(), state.size);
    if (!frame) return;
    const { width, height } = state.size;
    const view = frame.view;
    const k = Math.max(width / view.width, height / view.height);
    // Cover the canvas with the fair view (its aspect is clamped, so extreme shapes crop).
    controller.setView({ center: [view.x, view.y], size: [width / k, height / k] });
  }, -2);
  return null;
}

/** What the SDF layer reports about its last frame: adaptive render scales and GI cascades run. */
export interface LayerStats {
  distanceScale: number;
  lightsScale: number;
  giCascades: number;
}

export interface WorldSceneProps {
  index: SceneIndex;
  /** Advances the game for this frame and returns what to draw (null before the first state). */
  onFrame(now: number, size: { width: number; height: number }): FrameState | null;
  /** Receives a reader of the layer's render scales and GI cascades (metrics, frame statistics). */
  scalesRef: { current: () => LayerStats };
  /** Global illumination: lamps and projectiles become emitters (the "GI" graphics setting). */
  gi?: boolean;
}

function Scales({ scalesRef }: Pick<WorldSceneProps, 'scalesRef'>) {
  const controller = useSdfLayerController();
  scalesRef.current = () => ({
    distanceScale: controller.sdf.settings.distanceScale,
    lightsScale: controller.sdf.settings.lightsScale,
    // Whether GI really runs (it is unavailable without float render targets).
    giCascades: controller.sdf.stats.giCascades,
  });
  return null;
}

/**
 * The world drawn with react-sdf2d: planets tinted by ownership, lamps as lights, characters as
 * soft blobs, projectiles as small lights. React re-renders only when entities appear or vanish;
 * movement is written into the drawables through refs in `useFrame`. With `gi`, lamps and
 * projectiles are glowing discs lighting the world through three-sdf2d's radiance cascades
 * (characters keep their direct team light, which GI also carries on as bounce light).
 */
export function WorldScene({ index, onFrame, scalesRef, gi = false }: WorldSceneProps) {
  const planets = useIds(index, (i) => i.planets);
  const lamps = useIds(index, (i) => i.lamps);
  const characters = useIds(index, (i) => i.characters);
  return (
    <SdfScene
      gi={gi}
      view={{ center: [0, 0], area: FAIR_VIEW_AREA }}
      canvas={{ gl: { alpha: true, antialias: false } }}
      settings={{
        // The CSS gradient behind the canvas is the sky; lights brighten it through this opacity.
        backgroundColor: new Color(1, 1, 1),
        backgroundOpacity: 0.3,
        ambientLight: new Color(0.35, 0.3, 0.4),
        lightCutoffDistance: 600,
        // The world has no thin walls (planets are hundreds of units wide, characters' feet 40,
        // ≥ 10 px at the fair view): coarser cascade probes than the library's 6 px lose nothing.
        giProbeSpacing: GI_PROBE_SPACING,
      }}
    >
      <FrameDriver onFrame={onFrame} />
      <Scales scalesRef={scalesRef} />
      {planets.map((id) => (
        <Planet key={id} id={id} index={index} />
      ))}
      {lamps.map((id) => {
        const lamp = index.lampById.get(id);
        if (lamp && gi)
          return (
            <Circle
              key={id}
              center={[lamp.x, lamp.y]}
              radius={GI_LAMP_RADIUS}
              color={lamp.color}
              emission={lamp.color}
              emissionIntensity={lamp.intensity * LAMP_EMISSION}
            />
          );
        return lamp ? (
          <CircleLight
            key={id}
            center={[lamp.x, lamp.y]}
            color={lamp.color}
            intensity={lamp.intensity * LAMP_REACH}
          />
        ) : null;
      })}
      {characters.map((id) => (
        <Character key={id} id={id} index={index} />
      ))}
      {gi ? <GlowingProjectiles index={index} /> : <Projectiles index={index} />}
    </SdfScene>
  );
}
