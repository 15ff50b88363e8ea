import { useEffect, useState } from 'react';
import type { SdfFrameStats } from 'three-sdf2d';
import { useSdfLayer } from '../context.js';
import type { SdfLayerController } from '../layer/controller.js';

/** A snapshot of the layer's numbers; a new object each time it is refreshed. */
export interface SdfInsights extends SdfFrameStats {
  /** Smoothed frames per second of continuous rendering (0 with `frameloop="demand"`). */
  fps: number;
  /** Smoothed time between frames, ms. */
  frameMs: number;
  /** Render scales in use (set by you or the autoscaler). */
  distanceScale: number;
  lightsScale: number;
  /** Autoscaler level index, or −1 without autoscaler. */
  qualityLevel: number;
  /** Shader programs three has compiled on this renderer. */
  programs: number;
}

/** Reads the current numbers of a layer (plain function, usable outside React). */
export function readInsights(layer: SdfLayerController): SdfInsights {
  const { sdf, clock, autoscaler } = layer;
  return {
    ...sdf.stats,
    fps: clock.fps,
    frameMs: clock.frameMs,
    distanceScale: sdf.settings.distanceScale,
    lightsScale: sdf.settings.lightsScale,
    qualityLevel: autoscaler ? autoscaler.level : -1,
    programs: layer.gl.info.programs?.length ?? 0,
  };
}

/**
 * The layer's insights (per-frame stats, fps, scales), refreshed every `intervalMs`. Only the calling
 * component re-renders, at that rate; the frame loop itself never touches React.
 *
 * @example
 * ```tsx
 * function Hud() {
 *   const insights = useSdfInsights(500);
 *   return <Html>{insights.fps.toFixed(0)} fps, {insights.tilesDrawn} tiles</Html>;
 * }
 * ```
 */
export function useSdfInsights(intervalMs = 1000): SdfInsights {
  const layer = useSdfLayer('useSdfInsights()');
  const [insights, setInsights] = useState(() => readInsights(layer));
  useEffect(() => {
    setInsights(readInsights(layer));
    const timer = setInterval(() => setInsights(readInsights(layer)), intervalMs);
    return () => clearInterval(timer);
  }, [layer, intervalMs]);
  return insights;
}
