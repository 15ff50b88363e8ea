/**
 * Presses that survive slow frames. Input is read once per display frame; a button pressed and
 * released between two reads (a 20 ms click during a 150 ms frame: a GC pause, a phone under
 * thermal limits) would never be seen as held. A latch remembers every press until a read takes it.
 */

/** Most presses a latch keeps waiting (a burst beyond this is one long press anyway). */
const MAX_PENDING = 4;

/** One button's state at a read: held now, and whether a press started since the last read. */
export interface LatchedButton {
  /** The button is down at the moment of the read. */
  readonly held: boolean;
  /**
   * A press started since the last read (it may already have been released). One per read; a read
   * with a press reports `held` false.
   */
  readonly pressed: boolean;
}

/**
 * A button read once per frame that never loses a press: {@link press} and {@link release} come
 * from events (or a fast poll), {@link read} from the frame. Two presses between two reads are
 * handed out in two consecutive reads, so each can fire once.
 */
export class PressLatch {
  private down = false;
  private pending = 0;

  /** The button went down (repeats while down, such as key auto-repeat, are one press). */
  press(): void {
    if (this.down) return;
    this.down = true;
    this.pending = Math.min(MAX_PENDING, this.pending + 1);
  }

  /** The button went up. */
  release(): void {
    this.down = false;
  }

  /** Sets the button from a polled state (a gamepad): a change to down is a press. */
  set(down: boolean): void {
    if (down) this.press();
    else this.release();
  }

  /**
   * The state for this frame; takes one waiting press. A frame's input stands for the time since
   * the frame before, so a press that began in it counts only as the press (one shot), not as held
   * through all of that time (a 20 ms click read in a 150 ms frame would fire twice); the hold
   * counts from the next read on.
   */
  read(): LatchedButton {
    const pressed = this.pending > 0;
    if (pressed) this.pending--;
    return { held: this.down && !pressed, pressed };
  }

  /** Forgets everything (the window lost focus). */
  reset(): void {
    this.down = false;
    this.pending = 0;
  }
}

/**
 * Keys read once per frame that never lose a tap: a key pressed and released between two reads
 * still counts as held in the next read (one frame of movement).
 */
export class KeyLatch {
  readonly held = new Set<string>();
  private readonly tapped = new Set<string>();

  press(code: string): void {
    this.held.add(code);
    this.tapped.add(code);
  }

  release(code: string): void {
    this.held.delete(code);
  }

  /** The keys that count as held this frame: those down now and those tapped since the last read. */
  read(): ReadonlySet<string> {
    if (this.tapped.size === 0) return this.held;
    const keys = new Set([...this.held, ...this.tapped]);
    this.tapped.clear();
    return keys;
  }

  reset(): void {
    this.held.clear();
    this.tapped.clear();
  }
}
