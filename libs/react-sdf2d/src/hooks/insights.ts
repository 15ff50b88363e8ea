import { useEffect, useState } from 'react';
import type { SdfInsights } from 'three-sdf2d';
import { useSdfLayer } from '../context.js';

/**
 * three-sdf2d's insights of the layer (WebGL info, fps, per-pass scale, size, GPU ms, tiles, objects
 * per tile), refreshed every `intervalMs`; null while the WebGL context is lost. Only the calling
 * component re-renders, at that rate; the frame loop never touches React.
 *
 * @example
 * ```tsx
 * function Stats({ onStats }: { onStats: (text: string) => void }) {
 *   const insights = useSdfInsights(500);
 *   useEffect(() => onStats(insights ? `${insights.fps.toFixed(0)} fps` : 'context lost'), [insights, onStats]);
 *   return null;
 * }
 * ```
 */
export function useSdfInsights(intervalMs = 1000): SdfInsights | null {
  const layer = useSdfLayer('useSdfInsights()');
  const [insights, setInsights] = useState(() => layer.insights.get());
  useEffect(() => {
    setInsights(layer.insights.get());
    const timer = setInterval(() => setInsights(layer.insights.get()), intervalMs);
    return () => clearInterval(timer);
  }, [layer, intervalMs]);
  return insights;
}
