/**
 * Touch controls as in decla.red: a finger that drags more than 8 px becomes a dynamic joystick
 * centred where it landed; a finger lifted before that is a tap and shoots toward where it touched;
 * a second finger shoots while it is down, toward where it is. Pure: fed touch points in CSS px.
 */

/** Drag distance that turns a touch into the joystick. */
export const JOYSTICK_THRESHOLD = 8;
/** Drag distance for full speed. */
export const JOYSTICK_RADIUS = 60;

interface Touch {
  id: number;
  startX: number;
  startY: number;
  x: number;
  y: number;
  /** A shooting finger a frame has read (see {@link TouchJoystick.readShooter}). */
  seen?: boolean;
}

export class TouchJoystick {
  private stick: Touch | null = null;
  private readonly pending = new Map<number, Touch>();
  private readonly shooters = new Map<number, Touch>();
  /** A tap's aim point, consumed by {@link takeTap}. */
  private tap: { x: number; y: number } | null = null;

  start(id: number, x: number, y: number): void {
    const touch = { id, startX: x, startY: y, x, y };
    // With the joystick held, any further finger shoots at once.
    if (this.stick) this.shooters.set(id, touch);
    else this.pending.set(id, touch);
  }

  move(id: number, x: number, y: number): void {
    const t =
      this.pending.get(id) ?? this.shooters.get(id) ?? (this.stick?.id === id ? this.stick : undefined);
    if (!t) return;
    t.x = x;
    t.y = y;
    if (this.pending.has(id) && Math.hypot(x - t.startX, y - t.startY) > JOYSTICK_THRESHOLD) {
      this.pending.delete(id);
      if (!this.stick) this.stick = t;
      else this.shooters.set(id, t);
      // Other fingers waiting to be classified now shoot.
      for (const [other, touch] of this.pending) {
        this.pending.delete(other);
        this.shooters.set(other, touch);
      }
    }
  }

  end(id: number): void {
    const t = this.pending.get(id);
    if (t) {
      this.pending.delete(id);
      this.tap = { x: t.x, y: t.y };
    }
    const shooter = this.shooters.get(id);
    // A second finger lifted before any frame read it still shoots once, as a tap there.
    if (shooter && !shooter.seen) this.tap = { x: shooter.x, y: shooter.y };
    this.shooters.delete(id);
    if (this.stick?.id === id) this.stick = null;
  }

  /** Joystick origin and knob in CSS px (for drawing), or null. */
  get knob(): { originX: number; originY: number; x: number; y: number } | null {
    const s = this.stick;
    if (!s) return null;
    const dx = s.x - s.startX;
    const dy = s.y - s.startY;
    const length = Math.hypot(dx, dy);
    const k = length > JOYSTICK_RADIUS ? JOYSTICK_RADIUS / length : 1;
    return { originX: s.startX, originY: s.startY, x: s.startX + dx * k, y: s.startY + dy * k };
  }

  /** Movement in world axes (y up), length ≤ 1. */
  get direction(): { x: number; y: number } {
    const s = this.stick;
    if (!s) return { x: 0, y: 0 };
    const dx = s.x - s.startX;
    const dy = s.y - s.startY;
    const length = Math.hypot(dx, dy);
    if (length <= JOYSTICK_THRESHOLD) return { x: 0, y: 0 };
    const k = Math.min(1, length / JOYSTICK_RADIUS) / length;
    return { x: dx * k, y: -dy * k };
  }

  /** Point (CSS px) a held second finger shoots toward, or null. */
  get shooter(): { x: number; y: number } | null {
    for (const t of this.shooters.values()) return { x: t.x, y: t.y };
    return null;
  }

  /** {@link shooter}, marking the finger as read by a frame (so lifting it is no tap). */
  readShooter(): { x: number; y: number } | null {
    for (const t of this.shooters.values()) {
      t.seen = true;
      return { x: t.x, y: t.y };
    }
    return null;
  }

  /** The last tap's point, once. */
  takeTap(): { x: number; y: number } | null {
    const tap = this.tap;
    this.tap = null;
    return tap;
  }

  reset(): void {
    this.stick = null;
    this.pending.clear();
    this.shooters.clear();
    this.tap = null;
  }
}
