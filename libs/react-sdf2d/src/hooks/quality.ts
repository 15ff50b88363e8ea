import { useEffect, useRef, useState } from 'react';
import type { QualityAutoscaler, QualityAutoscalerEventMap, QualityScales } from 'three-sdf2d';
import { useSdfLayer } from '../context.js';

/** A quality change, as the autoscaler reports it. */
export type SdfQualityChange = QualityAutoscalerEventMap['change'];

/** Callbacks of {@link useSdfQuality}, named like drei's `<PerformanceMonitor>`. */
export interface SdfQualityCallbacks {
  /** Quality went up (there was frame-rate headroom, or the load dropped). */
  onIncline?: (change: SdfQualityChange) => void;
  /** Quality went down (frames were too slow). */
  onDecline?: (change: SdfQualityChange) => void;
  /** Any change, including manual `setLevel`. */
  onChange?: (change: SdfQualityChange) => void;
}

/** What {@link useSdfQuality} returns; re-rendered only when the level changes. */
export interface SdfQualityState {
  /** The autoscaler, null when the layer has `autoscale={false}`: `setLevel`, `enabled`, `ladder`. */
  autoscaler: QualityAutoscaler | null;
  /** Current level index into `autoscaler.ladder` (−1 without autoscaler). */
  level: number;
  /** Scales in use. */
  scales: QualityScales;
  /** The last change, or null before the first one. */
  lastChange: SdfQualityChange | null;
}

/**
 * The quality autoscaler's state and events, in the spirit of drei's `PerformanceMonitor`: the
 * callbacks fire on every change (they may be inline functions; the latest ones are used) and the
 * component re-renders only when the level changes, never per frame.
 *
 * @example
 * ```tsx
 * const { level } = useSdfQuality({ onDecline: () => setEffects(false), onIncline: () => setEffects(true) });
 * ```
 */
export function useSdfQuality(callbacks: SdfQualityCallbacks = {}): SdfQualityState {
  const layer = useSdfLayer('useSdfQuality()');
  const latest = useRef(callbacks);
  latest.current = callbacks;
  const read = (lastChange: SdfQualityChange | null): SdfQualityState => {
    const { autoscaler, sdf } = layer;
    return {
      autoscaler,
      level: autoscaler ? autoscaler.level : -1,
      scales: autoscaler
        ? autoscaler.scales
        : { distanceScale: sdf.settings.distanceScale, lightsScale: sdf.settings.lightsScale },
      lastChange,
    };
  };
  const [state, setState] = useState(() => read(null));

  // biome-ignore lint/correctness/useExhaustiveDependencies: read() only closes over layer.
  useEffect(() => {
    const autoscaler = layer.autoscaler;
    setState(read(null));
    if (!autoscaler) return;
    const listener = (event: SdfQualityChange & { type: 'change' }): void => {
      const { onIncline, onDecline, onChange } = latest.current;
      if (event.level > event.previousLevel) onIncline?.(event);
      else if (event.level < event.previousLevel) onDecline?.(event);
      onChange?.(event);
      setState(read(event));
    };
    autoscaler.addEventListener('change', listener);
    return () => autoscaler.removeEventListener('change', listener);
  }, [layer]);
  return state;
}
