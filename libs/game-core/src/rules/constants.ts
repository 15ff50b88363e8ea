/**
 * decla.red rules and numbers. Unless marked "ours", every value comes from
 * `shared/reference/reference-facts.md` (the decla.red baseline); "ours" marks numbers the reference
 * leaves open, chosen here and explained.
 */

/** Team index of "decla" (blue). Ownership 0 means fully owned by decla. */
export const TEAM_DECLA = 0;
/** Team index of "red". Ownership 1 means fully owned by red. */
export const TEAM_RED = 1;
/** A team index. */
export type Team = typeof TEAM_DECLA | typeof TEAM_RED;
/** Both teams, in index order. */
export const TEAMS: readonly Team[] = [TEAM_DECLA, TEAM_RED];
/** Display names per team index. */
export const TEAM_NAMES: readonly [string, string] = ['decla', 'red'];
/** Team colours (#4069a5 decla, #d15652 red). */
export const TEAM_COLORS: readonly [string, string] = ['#4069a5', '#d15652'];
/** Colour of neutral planets, rgb(82,165,64). */
export const NEUTRAL_COLOR = '#52a540';
/** Background gradient, rgb(90,38,43) → rgb(43,39,73). */
export const BACKGROUND_GRADIENT: readonly [string, string] = ['#5a262b', '#2b2749'];

// ── World generation ────────────────────────────────────────────────────────────────────────────
/** Default world size; used as the radius of the generated disc (rings run out to it). */
export const WORLD_SIZE = 8000;
/** Objects are generated on rings every 500 units from the origin. */
export const WORLD_RING_SPACING = 500;
/** Ours: spots along a ring are 500 units of arc apart (the reference gives the ring spacing only). */
export const WORLD_SPOT_SPACING = 500;
/** Probability that a ring spot tries a lamp (else a planet). */
export const LAMP_CHANCE = 0.5;
/** A lamp needs the world SDF above this at its spot. */
export const LAMP_MIN_SDF = 200;
/** A lamp needs no other lamp within this distance. */
export const LAMP_MIN_LAMP_DISTANCE = 2500;
/** A planet needs the world SDF above this at its spot. */
export const PLANET_MIN_SDF = 1400;
/** A planet needs no lamp within this distance. */
export const PLANET_MIN_LAMP_DISTANCE = 1700;
/** Size (diameter) range of the first planet, at the origin. */
export const FIRST_PLANET_SIZE: readonly [number, number] = [1600, 2400];
/** Size (diameter) range of the other planets. */
export const PLANET_SIZE: readonly [number, number] = [300, 1600];
/** Planets are noisy 7-gons. */
export const PLANET_VERTEX_COUNT = 7;
/** Ours: each vertex radius varies by ±20 % and its angle by ±0.3 of a sector, for lumpy shapes. */
export const PLANET_VERTEX_JITTER = 0.2;
export const PLANET_ANGLE_JITTER = 0.3;
/** Ours: outline noise amplitude as a fraction of the radius (sum of three angular sines). */
export const PLANET_NOISE_AMPLITUDE = 0.03;
/** Ours: lamp light intensity range and drawn radius (lamps are lights; they do not collide). */
export const LAMP_INTENSITY: readonly [number, number] = [0.6, 1.4];
export const LAMP_RADIUS = 16;

// ── Characters ──────────────────────────────────────────────────────────────────────────────────
/** Head circle: radius 50 at (0, 65) in the character frame (y = up, away from gravity). */
export const HEAD_RADIUS = 50;
export const HEAD_OFFSET_Y = 65;
/** Feet circles: radius 20 at (±20, 0). */
export const FOOT_RADIUS = 20;
export const FOOT_OFFSET_X = 20;
/** Spring constants holding the circles to their places (per unit of displacement, mass 1). */
export const FOOT_SPRING = 3000;
export const HEAD_SPRING = 7000;
/** Longest name in characters. */
export const NAME_MAX_LENGTH = 20;
/** Starting health; no regeneration. */
export const MAX_HEALTH = 100;
/** Movement force (mass 1 → acceleration, units/s²) at full input. */
export const MOVEMENT_FORCE = 120000;
/**
 * Ours: linear drag (1/s). The reference gives forces without the drag they fought against; 200/s
 * makes the top flying speed 600 u/s (120000 / 200) and the fall speed under maximal gravity 250 u/s.
 */
export const CHARACTER_DRAG = 200;
/** Ours: rate (1/s) at which a character turns toward "up = away from gravity" (exponential). */
export const ALIGN_RATE = 8;

// ── Gravity ─────────────────────────────────────────────────────────────────────────────────────
/** Gravity toward a planet: 5000 · ((800 / d)^1.5 − 1) clamped to [0, 50000]; d = distance to surface. */
export const GRAVITY_SCALE = 5000;
export const GRAVITY_REFERENCE_DISTANCE = 800;
export const GRAVITY_EXPONENT = 1.5;
export const GRAVITY_MAX = 50000;
/** Gravity is zero beyond the reference distance from the surface (the formula goes negative). */
export const GRAVITY_RANGE = GRAVITY_REFERENCE_DISTANCE;

// ── Shooting ────────────────────────────────────────────────────────────────────────────────────
export const MAX_ENERGY = 80;
/** Energy regeneration per second. */
export const ENERGY_REGEN = 80;
/** A shot takes this fraction of the current energy as its strength… */
export const SHOT_ENERGY_FRACTION = 0.5;
/** …up to this strength. */
export const MAX_SHOT_STRENGTH = 40;
/** Ours: shortest time between shots while `shoot` is held (decla.red fired once per click). */
export const SHOT_INTERVAL = 0.15;
/** Ours: shots weaker than this are not fired (empty energy would spray harmless dust). */
export const MIN_SHOT_STRENGTH = 2;
export const PROJECTILE_SPEED = 2500;
export const PROJECTILE_RADIUS = 20;
/** Strength lost per second; damage equals the remaining strength. */
export const PROJECTILE_FADE = 20;
/** Surfaces bounce a projectile at most twice; the third contact removes it. */
export const PROJECTILE_MAX_BOUNCES = 2;
export const PROJECTILE_RESTITUTION = 0.9;

// ── Conquest and score ──────────────────────────────────────────────────────────────────────────
/** Ownership change per second per character standing on a planet. */
export const CONQUEST_RATE = 0.5 / 4;
/** Drift back toward neutral per second while nobody stands on it. */
export const CONQUEST_DECAY = 0.5 / 24;
/** A planet is neutral while |ownership − 0.5| < this. */
export const NEUTRAL_BAND = 0.1;
/** Ours: a character counts as "on" a planet when its feet are within this of the surface. */
export const ON_PLANET_DISTANCE = 40;
/** Each owned planet gives its team one point per this many seconds. */
export const POINT_INTERVAL = 1.5;
export const POINTS_PER_PLANET = 1;
export const POINTS_PER_KILL = 10;
export const SCORE_LIMIT = 1000;
/** End card duration before a new world. */
export const END_CARD_SECONDS = 6;
export const RESPAWN_SECONDS = 5;
/** Ours: the respawn spiral steps 60 units and turns 0.5 rad per step, up to 400 steps. */
export const RESPAWN_SPIRAL_STEP = 60;
export const RESPAWN_SPIRAL_TURN = 0.5;
export const RESPAWN_SPIRAL_TRIES = 400;
/**
 * Ours: at a round start nobody is a "living teammate" yet (decla.red spawned each team as one crowd
 * around its first character). Each team instead gets one half of the world (split by a random line
 * through the origin, new every round) and starts there in squads of this many, one squad per planet,
 * the squads' planets as far apart as the half allows. A squad still spawns together (the respawn
 * spiral around one spot), but no client's view starts with a whole team in it.
 */
export const ROUND_START_SQUAD = 3;
/**
 * Ours: a round-start planet's centre lies at least this far inside its team's half (when the half
 * has one), and the squad stands on its far side, so the two teams start well out of each other's view.
 */
export const ROUND_START_FRONT_GAP = 1500;

// ── Bots (decla.red NPC rule table) ─────────────────────────────────────────────────────────────
export const BOT_DECISION_INTERVAL = 1;
export const BOT_FLEE_ANY_DISTANCE = 200;
export const BOT_FLEE_ENEMY_DISTANCE = 500;
export const BOT_CHASE_MIN_DISTANCE = 1000;
export const BOT_CHASE_SCAN_DISTANCE = 2000;
export const BOT_SHOOT_DISTANCE = 1000;
export const BOT_AIM_JITTER = 200;
export const BOT_SHOOT_INTERVAL = 0.5;
export const BOT_SHOOT_CHANCE = 0.5;
/** Default bot (NPC) count and player limit from the decla.red CLI. */
export const BOT_COUNT = 16;
export const PLAYER_LIMIT = 16;

// ── Timing and view ─────────────────────────────────────────────────────────────────────────────
/**
 * 200 Hz physics, as decla.red. At 5 ms a projectile moves 12.5 units, less than the smallest
 * circle's diameter (40), so overlap tests cannot tunnel; the head spring (ω = √7000 ≈ 84 rad/s)
 * stays well inside the semi-implicit Euler stability limit (ω·dt = 0.42 < 2).
 */
export const PHYSICS_HZ = 200;
/** Network patch rate suggested to the server (decla.red used 25 Hz; the issue asks for 20). */
export const PATCH_HZ = 20;
/**
 * Most inputs per second the game client sends, whatever the display's refresh rate: changes between
 * two sends are coalesced into the later one. 40 Hz is 25 ms, exactly 5 physics steps at
 * {@link PHYSICS_HZ} and 2 inputs per patch at {@link PATCH_HZ}, so every send lands on a step and
 * the server's echo of it comes with the next patch or the one after.
 */
export const INPUT_HZ = 40;
/**
 * Lag compensation: a shot is tested against its targets as the shooter saw them, at most this far
 * in the past (ms). Beyond it (a round trip plus the 100 ms interpolation delay above ~150 ms) the
 * shooter has to lead; a target that has been in cover longer than this is safe.
 */
export const MAX_REWIND_MS = 250;
/** Every player sees 1920×1080×4 world units² whatever the aspect ratio. */
export const FAIR_VIEW_AREA = 1920 * 1080 * 4;
/** Ours: the fair view's aspect ratio is clamped to [1/3, 3] so no window shape sees much further. */
export const FAIR_VIEW_MAX_ASPECT = 3;
/**
 * Objects intersecting the view grown by this factor are sent to the client (plus a character's
 * 200-unit reach): enough for a walking character to have been received ~0.5 s before it shows.
 */
export const VIEW_MARGIN = 1.1;
/**
 * Ours, for 256-player rooms: a client's interest holds at most this many characters and
 * projectiles (the nearest to its view centre) and arrows to the nearest this-many off-screen
 * characters per team, so a crowded battle cannot blow up one client's bandwidth: a moving
 * character costs ~31 bytes a patch, so 24 of them are ~15 KB/s at 20 Hz (the server's
 * `bench:server` bandwidth model). A view of decla.red's 32-character rooms rarely holds that many.
 */
export const VIEW_MAX_CHARACTERS = 24;
export const VIEW_MAX_PROJECTILES = 96;
export const VIEW_MAX_DIRECTIONS_PER_TEAM = 16;
/** decla.red client: snap instead of blending when the prediction error exceeds this. */
export const SNAP_DISTANCE = 200;
