// Shared helpers for the component tests: @react-three/test-renderer with a mocked WebGL context.
// The mock cannot execute draws, so SdfRenderer.render is replaced by a recorder; pixels are the
// browser test's job (e2e/tests/react-basic.spec.ts).
import type { RootState } from '@react-three/fiber';
import { useThree } from '@react-three/fiber';
import ReactThreeTestRenderer from '@react-three/test-renderer';
import type { ReactNode } from 'react';
import { SdfRenderer } from 'three-sdf2d';
import { vi } from 'vitest';
import { type SdfLayerController, useSdfLayerController } from '../../src/index.js';

export interface Probe {
  layer: SdfLayerController | null;
  state: RootState | null;
}

/** Captures the nearest layer controller and the r3f state on every render. */
export function Capture({ probe }: { probe: Probe }): ReactNode {
  probe.layer = useSdfLayerController();
  probe.state = useThree();
  return null;
}

export function newProbe(): Probe {
  return { layer: null, state: null };
}

/** Records every SdfRenderer.render call (target per call) instead of drawing. */
export function recordRenders(): { targets: unknown[]; restore: () => void } {
  const targets: unknown[] = [];
  const spy = vi.spyOn(SdfRenderer.prototype, 'render').mockImplementation((target) => {
    targets.push(target ?? null);
  });
  return { targets, restore: () => spy.mockRestore() };
}

export const create = ReactThreeTestRenderer.create;
export const act = ReactThreeTestRenderer.act;
