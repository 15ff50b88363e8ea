import { MAX_SHOT_STRENGTH, PROJECTILE_RADIUS } from '@decla-red/game-core';
import { useFrame } from '@react-three/fiber';
import { useRef } from 'react';
import { Circle, CircleLight } from 'react-sdf2d';
import type { CircleLight as CircleLightShape, Circle as CircleShape } from 'three-sdf2d';
import type { ProjectileFrame } from '../frame/frame.js';
import { TEAM_CSS } from './palette.js';
import type { SceneIndex } from './scene-index.js';

/** Projectile lights are pooled: no React work when shots come and go. */
const PROJECTILE_POOL = 48;
/** GI mode: a projectile is a glowing disc of its game radius, radiance 2–4 by its strength. */
const PROJECTILE_EMISSION = 2;

/**
 * The pooled drawables of the frame's projectiles: each frame, one per projectile gets `show(item, p)`
 * and the rest of the pool is hidden (a fixed pool, so React never mounts shapes mid-game).
 */
function useProjectilePool<T extends { visible: boolean }>(
  index: SceneIndex,
  show: (item: T, p: ProjectileFrame) => void,
): (item: T | null, i: number) => void {
  const refs = useRef<(T | null)[]>([]);
  useFrame(() => {
    const list = index.frame?.projectiles ?? [];
    for (let i = 0; i < PROJECTILE_POOL; i++) {
      const item = refs.current[i];
      if (!item) continue;
      const p = list[i];
      item.visible = p !== undefined;
      if (p) show(item, p);
    }
  }, -1);
  return (item, i) => {
    refs.current[i] = item;
  };
}

/** Projectiles as small team-coloured lights, from a fixed pool (hidden when unused). */
export function Projectiles({ index }: { index: SceneIndex }) {
  const attach = useProjectilePool<CircleLightShape>(index, (light, p) => {
    light.center.set(p.x, p.y);
    light.intensity = 20 + p.strength * 3;
    light.color.set(TEAM_CSS[p.team === 1 ? 1 : 0]).multiplyScalar(3);
  });
  return (
    <>
      {Array.from({ length: PROJECTILE_POOL }, (_, i) => (
        <CircleLight key={i} ref={(light) => attach(light, i)} visible={false} intensity={20} />
      ))}
    </>
  );
}

/** GI mode: projectiles as small glowing discs (emitters of the radiance cascades), pooled too. */
export function GlowingProjectiles({ index }: { index: SceneIndex }) {
  const attach = useProjectilePool<CircleShape>(index, (disc, p) => {
    disc.center.set(p.x, p.y);
    disc.emission.set(TEAM_CSS[p.team === 1 ? 1 : 0]);
    disc.color.copy(disc.emission);
    disc.emissionIntensity = PROJECTILE_EMISSION * (1 + p.strength / MAX_SHOT_STRENGTH);
  });
  return (
    <>
      {Array.from({ length: PROJECTILE_POOL }, (_, i) => (
        <Circle key={i} ref={(disc) => attach(disc, i)} visible={false} radius={PROJECTILE_RADIUS} />
      ))}
    </>
  );
}
