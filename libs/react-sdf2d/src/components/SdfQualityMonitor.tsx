import type { ReactNode } from 'react';
import { type SdfQualityCallbacks, useSdfQuality } from '../hooks/quality.js';

/** Props of {@link SdfQualityMonitor}. */
export interface SdfQualityMonitorProps extends SdfQualityCallbacks {
  children?: ReactNode;
}

/**
 * drei's `<PerformanceMonitor>` for the SDF autoscaler: place it inside a layer and get
 * `onIncline` / `onDecline` / `onChange` when the render scales change.
 *
 * @example
 * ```tsx
 * <SdfScene>
 *   <SdfQualityMonitor onDecline={() => setBlur(false)} onIncline={() => setBlur(true)} />
 * </SdfScene>
 * ```
 */
export function SdfQualityMonitor({ children, ...callbacks }: SdfQualityMonitorProps): ReactNode {
  useSdfQuality(callbacks);
  return children ?? null;
}
