import { Vector2 } from 'three';

/**
 * The world↔display mapping of a view area. World is y-up with `bottomLeft` at the bottom-left of
 * the output; display is CSS pixels with the origin at the top-left (DOM events).
 * Kept in float64 on the CPU: the GPU only ever sees positions relative to the view centre.
 */
export class ViewTransform {
  /** World position of the output's bottom-left corner. */
  readonly bottomLeft = new Vector2(0, 0);
  /** World size of the output. */
  readonly size = new Vector2(1, 1);
  /** Output size in CSS pixels. */
  readonly displaySize = new Vector2(1, 1);

  /** World centre of the view (the origin of the GPU's view space). */
  center(target = new Vector2()): Vector2 {
    return target.copy(this.size).multiplyScalar(0.5).add(this.bottomLeft);
  }

  displayToWorld(display: Vector2, target = new Vector2()): Vector2 {
    return target.set(
      this.bottomLeft.x + (display.x / this.displaySize.x) * this.size.x,
      this.bottomLeft.y + (1 - display.y / this.displaySize.y) * this.size.y,
    );
  }

  worldToDisplay(world: Vector2, target = new Vector2()): Vector2 {
    return target.set(
      ((world.x - this.bottomLeft.x) / this.size.x) * this.displaySize.x,
      (1 - (world.y - this.bottomLeft.y) / this.size.y) * this.displaySize.y,
    );
  }

  /** World point → view space (world minus view centre), in float64 before it becomes float32. */
  worldToView(world: Vector2, target = new Vector2()): Vector2 {
    return target.set(
      world.x - (this.bottomLeft.x + 0.5 * this.size.x),
      world.y - (this.bottomLeft.y + 0.5 * this.size.y),
    );
  }
}
