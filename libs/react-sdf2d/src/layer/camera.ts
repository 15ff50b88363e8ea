import type { Camera, OrthographicCamera, Vector2 } from 'three';

/**
 * Frames an orthographic camera on a world rectangle (y-up) so three.js content at world
 * coordinates overlays the SDF scene exactly: the camera moves to the rectangle's centre (z is
 * kept), looks down −z and spans it. Other cameras are left alone.
 */
export function frameOrthographic(camera: Camera, bottomLeft: Vector2, size: Vector2): void {
  if (!(camera as OrthographicCamera).isOrthographicCamera) return;
  const ortho = camera as OrthographicCamera & { manual?: boolean };
  // r3f re-frames non-manual orthographic cameras on resize; this one is ours now.
  ortho.manual = true;
  ortho.position.set(bottomLeft.x + 0.5 * size.x, bottomLeft.y + 0.5 * size.y, ortho.position.z);
  ortho.rotation.set(0, 0, 0);
  ortho.left = -0.5 * size.x;
  ortho.right = 0.5 * size.x;
  ortho.bottom = -0.5 * size.y;
  ortho.top = 0.5 * size.y;
  ortho.zoom = 1;
  ortho.updateProjectionMatrix();
}
