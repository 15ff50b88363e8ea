/**
 * Message names and payloads between the decla.red client and server. String names (not numbers) so
 * traffic reads in a debugger; both sides import these constants instead of spelling the strings.
 */

/** Room name the server registers and the client joins. */
export const ROOM_NAME = 'decla.red';

/** Messages a client sends. */
export const ClientMessage = {
  /**
   * Movement, aim and trigger as an input stream: one {@link InputFrame} per input step
   * (`INPUT_HZ`, 40 a second, 25 ms = 5 physics steps), whatever the display's frame rate. Each
   * message carries the newest {@link INPUT_REDUNDANCY} (3) frames, so a lost, late or throttled
   * message changes nothing: the server de-duplicates by `seq` and applies each frame once, at its
   * own input step. About 3 × 90 bytes, far below the server's 4 KB payload limit. The server takes
   * 60 a second (burst 20); more are dropped without penalty (the next message repeats them).
   */
  input: 'input',
  /**
   * Size of the client's view rectangle in world units; the server bounds it by the fair view.
   * Debounce resizes (the server takes 4 a second, burst 8).
   */
  view: 'view',
  /** Frame-rate report every 15 s, collected into the server's Prometheus histogram. */
  clientStats: 'clientStats',
} as const;
/** One of {@link ClientMessage}'s values. */
export type ClientMessageName = (typeof ClientMessage)[keyof typeof ClientMessage];

/** Messages the server sends. */
export const ServerMessage = {
  /** Sent once after joining (and after reconnecting): who you are and how the room runs. */
  welcome: 'welcome',
  /** Directions to living characters outside your view, at the patch rate. */
  directions: 'directions',
  /**
   * Game events since the last patch, as an array of game-core `SimEvent`s: those near you (shot,
   * hit, respawn, point; at most the 6 nearest per patch), every one about you, and those of global
   * interest (kill, captured, roundEnd, roundStart). Amounts and coordinates are whole numbers and
   * `tick` is left out, except on your own shots; others' `shot` and `hit` events come without
   * `projectileId` and `shotId`, which only their shooter matches.
   */
  events: 'events',
  /** Planet owners and your allies' positions for the minimap, once a second. */
  minimap: 'minimap',
  /**
   * The server refused one of your messages as invalid (a strike); `reason` says why. At most one
   * per second. Valid messages over budget are dropped without it.
   */
  rejected: 'rejected',
  /**
   * The server is shutting down (a restart or deploy): a {@link ShutdownMessage}, sent just before
   * the room closes with code 4001. Clients show "server restarting" and may join again shortly.
   */
  shutdown: 'shutdown',
} as const;
/** One of {@link ServerMessage}'s values. */
export type ServerMessageName = (typeof ServerMessage)[keyof typeof ServerMessage];

/**
 * Options passed to `client.joinOrCreate(ROOM_NAME, options)`. Not `name`: Colyseus merges join
 * options into room options, where `name` is the room's name.
 */
export interface JoinOptions {
  /**
   * Player name, 1–20 characters after trimming; control, invisible and line-breaking characters
   * and more than 2 stacked combining marks are refused (`PlayerNameSchema`).
   */
  playerName: string;
  /**
   * With `joinOrCreate`: open a new private room (never listed, never matched; friends join it by
   * its id, the room code) instead of joining the best public one. Servers without the rule ignore it.
   */
  private?: boolean | undefined;
}

/** Frames each {@link InputMessage} carries: the newest input step and the two before it. */
export const INPUT_REDUNDANCY = 3;

/** One input step of a player. Movement and aim are directions in world axes. */
export interface InputFrame {
  /** The client's input-step counter: +1 per step (25 ms), unsigned 32-bit, wrapping. */
  seq: number;
  /** Walk direction, each axis in [-1, 1] (world axes: +x right, +y up). */
  moveX: number;
  moveY: number;
  /** Aim direction (any length, normalised by the server; a zero vector keeps the last aim), ±1e6. */
  aimX: number;
  aimY: number;
  /** True while the trigger is held: the server fires whenever energy and the shot interval allow. */
  shoot: boolean;
  /**
   * Lag compensation: the server tick (`state.tick`, fractional) the player's screen showed the
   * other characters at when this frame was produced (its interpolation time). Shots of this frame
   * are tested against the targets as they were then, at most `MAX_REWIND_MS` (250 ms) ago.
   * Omitted: no rewind.
   */
  viewTick?: number | undefined;
  /**
   * A shot the client fired (and already shows) in this step: its own id, 1–2³²−1, echoed as
   * `shotId` in the server's `shot` event so the client can match its predicted projectile. The
   * server fires it when energy and the shot interval allow; a refused shot has no `shot` event.
   */
  shot?: number | undefined;
}

/**
 * An {@link InputFrame} with the given fields and neutral defaults for the rest: seq 0, standing
 * still, a zero aim (the character keeps its last aim), trigger released, no rewind, no shot. The
 * controls start from it; the pacer stamps the seq.
 *
 * @example
 * ```ts
 * sim.setInput('p', inputFrame({ moveX: 1, aimX: 1 }));
 * ```
 */
export function inputFrame(fields: Partial<InputFrame> = {}): InputFrame {
  return { seq: 0, moveX: 0, moveY: 0, aimX: 0, aimY: 0, shoot: false, ...fields };
}

/**
 * Payload of {@link ClientMessage.input}: 1–{@link INPUT_REDUNDANCY} frames, oldest first. A lone
 * {@link InputFrame} (the older payload) is read as a one-frame message.
 */
export interface InputMessage {
  frames: InputFrame[];
}

/**
 * A client message by name with its payload: what the server's session queue holds once the
 * message passed its schema (`validateClientMessage`), and what the room's tick applies.
 */
export type ClientPayload =
  | { readonly type: typeof ClientMessage.input; readonly value: InputMessage }
  | { readonly type: typeof ClientMessage.view; readonly value: ViewMessage }
  | { readonly type: typeof ClientMessage.clientStats; readonly value: ClientStatsMessage };

/** Payload of {@link ClientMessage.view}: the client's visible world size. */
export interface ViewMessage {
  /** World units, 1–100 000. */
  width: number;
  height: number;
}

/** Payload of {@link ClientMessage.clientStats}. */
export interface ClientStatsMessage {
  /** Frames per second the client measured, 0–1000. */
  fps: number;
  /** Render scale of the distance pass, 0–4. */
  distanceScale: number;
  /** Render scale of the lights pass, 0–4. */
  lightsScale: number;
  /** The client's smoothed round trip, ms, 0–10 000: shown beside your name on the scoreboard. */
  ping?: number | undefined;
}

/** Payload of {@link ServerMessage.shutdown}. */
export interface ShutdownMessage {
  /** Why, for people: e.g. "server restarting". */
  reason: string;
  /** Seconds until the server stops at the latest. */
  drainSeconds: number;
}

/** Payload of {@link ServerMessage.welcome}. */
export interface WelcomeMessage {
  /** Key of your character in `state.characters` and `state.players`. */
  characterId: string;
  /** 0 = decla, 1 = red. */
  team: number;
  /** Largest view rectangle the server honours, in world units, for your last `view` message. */
  viewWidth: number;
  viewHeight: number;
  physicsRate: number;
  patchRate: number;
  /** The room is private (unlisted; joined by its code): every player's HUD says so. */
  privateRoom: boolean;
}

/** Payload of {@link ServerMessage.directions}: angles in whole degrees, 0 = +x, counter-clockwise. */
export interface DirectionsMessage {
  /** Directions to living characters of your team outside your view. */
  allies: number[];
  /** Directions to living characters of the other team outside your view. */
  enemies: number[];
}

/**
 * World units per step of {@link MinimapMessage.allies}' coordinates: far below a minimap pixel
 * (a phone's minimap shows ~400 units per pixel at 256 players), and small enough numbers that
 * msgpack sends most in 1–2 bytes.
 */
export const MINIMAP_UNIT = 100;

/**
 * Payload of {@link ServerMessage.minimap}. The client generates the round's planets from the
 * seed; this adds what changes: who owns each one, and where your team is (never the enemy).
 */
export interface MinimapMessage {
  /** Owner of each planet by id: 0 decla, 1 red, −1 neutral. */
  owners: number[];
  /** Living allies (you included) as [x0, y0, x1, y1, …] in {@link MINIMAP_UNIT} steps. */
  allies: number[];
}

/** Payload of {@link ServerMessage.rejected}. */
export interface RejectedMessage {
  type: string;
  reason: string;
}
