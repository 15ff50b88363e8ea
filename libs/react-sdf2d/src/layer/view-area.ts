import type { Vector2 } from 'three';
import { copyVector2, type Vector2Input } from '../props/apply-props.js';

/**
 * Which part of the world the layer shows (world units, y-up). Forms that give only one extent, or an
 * area, follow the canvas aspect ratio so circles stay round:
 * - `{ bottomLeft, size }` / `{ center, size }`: exactly this rectangle (stretched if the aspect differs).
 * - `{ center, width }` or `{ center, height }`: one extent fixed, the other from the aspect ratio.
 * - `{ center, area }`: a fixed world area whatever the window shape (decla.red's fair view).
 * - `{ center?, pixelSize }`: `pixelSize` world units per CSS pixel (1 when no view is given).
 */
export type SdfViewArea =
  | { readonly bottomLeft: Vector2Input; readonly size: Vector2Input }
  | { readonly center: Vector2Input; readonly size: Vector2Input }
  | { readonly center: Vector2Input; readonly width: number }
  | { readonly center: Vector2Input; readonly height: number }
  | { readonly center: Vector2Input; readonly area: number }
  | { readonly center?: Vector2Input; readonly pixelSize: number };

/**
 * Resolves `view` for a canvas of `width × height` CSS pixels into the world rectangle
 * (`bottomLeft`, `size` are written in place). Without a view, one world unit is one CSS pixel and the
 * origin is the bottom-left corner.
 */
export function resolveViewArea(
  view: SdfViewArea | undefined,
  width: number,
  height: number,
  bottomLeft: Vector2,
  size: Vector2,
): void {
  const w = Math.max(width, 1);
  const h = Math.max(height, 1);
  const aspect = w / h;
  if (view === undefined) {
    bottomLeft.set(0, 0);
    size.set(w, h);
    return;
  }
  if ('bottomLeft' in view) {
    copyVector2(bottomLeft, view.bottomLeft);
    copyVector2(size, view.size);
    return;
  }
  if ('size' in view) copyVector2(size, view.size);
  else if ('width' in view) size.set(view.width, view.width / aspect);
  else if ('height' in view) size.set(view.height * aspect, view.height);
  else if ('area' in view) size.set(Math.sqrt(view.area * aspect), Math.sqrt(view.area / aspect));
  else size.set(w * view.pixelSize, h * view.pixelSize);
  if (view.center === undefined) bottomLeft.set(0, 0);
  else copyVector2(bottomLeft, view.center).addScaledVector(size, -0.5);
}

function sameValue(a: unknown, b: unknown): boolean {
  if (Object.is(a, b)) return true;
  if (typeof a !== 'object' || typeof b !== 'object' || a === null || b === null) return false;
  const x = a as Record<string, unknown>;
  const y = b as Record<string, unknown>;
  return (
    Array.isArray(a) === Array.isArray(b) &&
    (Array.isArray(a) ? ['0', '1'] : ['x', 'y']).every((k) => Object.is(x[k], y[k]))
  );
}

/** Compares two view areas field by field (vectors by component): a cheap test at every render. */
export function sameView(a: SdfViewArea | undefined, b: SdfViewArea | undefined): boolean {
  if (a === b) return true;
  if (!a || !b) return false;
  const x = a as Record<string, unknown>;
  const y = b as Record<string, unknown>;
  const keys = Object.keys(x);
  return keys.length === Object.keys(y).length && keys.every((k) => sameValue(x[k], y[k]));
}
