import {
  type DirectionsMessage,
  FOOT_OFFSET_X,
  FOOT_RADIUS,
  HEAD_OFFSET_Y,
  HEAD_RADIUS,
  MAX_HEALTH,
  type Sample,
  type SnapshotBuffer,
} from '@decla-red/game-core';
import type { RemoteProjectiles } from '../mirror/remote-projectiles.js';
import type { WorldModel } from '../mirror/world-model.js';
import type { CoreStepper } from '../prediction/core-stepper.js';
import type { Predictor } from '../prediction/predictor.js';
import type { ShotPredictor } from '../prediction/shot-predictor.js';
import { FollowCamera } from './camera.js';
import { type CharacterFrame, type Circle, type FrameState, toWorld } from './frame.js';

/** The parts of a session a frame is built from. */
export interface FrameSource {
  readonly buffer: SnapshotBuffer;
  readonly world: WorldModel;
  readonly frame: FrameState;
  readonly selfId: string;
  readonly predictor: Predictor | null;
  /** Own predicted shots (drawn instead of the server's copies of them). */
  readonly shots?: ShotPredictor;
  /** Other players' projectiles, flown up to the drawn tick (remote-projectiles.ts). */
  readonly remote?: RemoteProjectiles | null;
  /** Who killed you, while you wait to respawn (null otherwise). */
  readonly killerId: string | null;
  serverSelf(): { x: number; y: number; alive: boolean; team: number; health: number } | undefined;
}

const cameras = new WeakMap<FrameState, FollowCamera>();
const samples = new Map<string, Sample>();
const pose = { x: 0, y: 0, angle: 0 };
const DEG = Math.PI / 180;

function remoteCharacter(id: string, s: Sample): CharacterFrame {
  const x = s['x'] ?? 0;
  const y = s['y'] ?? 0;
  const a = s['angle'] ?? 0;
  const circles: [Circle, Circle, Circle] = [
    toWorld(x, y, a, s['c0x'] ?? 0, s['c0y'] ?? HEAD_OFFSET_Y, HEAD_RADIUS),
    toWorld(x, y, a, s['c1x'] ?? -FOOT_OFFSET_X, s['c1y'] ?? 0, FOOT_RADIUS),
    toWorld(x, y, a, s['c2x'] ?? FOOT_OFFSET_X, s['c2y'] ?? 0, FOOT_RADIUS),
  ];
  const vx = s['vx'] ?? 0;
  const vy = s['vy'] ?? 0;
  const speed = Math.hypot(vx, vy);
  return {
    id,
    team: s['team'] ?? 0,
    isSelf: false,
    alive: (s['alive'] ?? 1) > 0,
    health: s['health'] ?? MAX_HEALTH,
    x,
    y,
    angle: a,
    circles,
    // Remote eyes look where the character goes, or ahead of its body when standing.
    lookX: speed > 30 ? vx / speed : -Math.sin(a) * 0.3,
    lookY: speed > 30 ? vy / speed : Math.cos(a) * 0.3,
  };
}

/**
 * Rebuilds `source.frame` for time `now`: remote characters from the snapshot buffer, other
 * players' projectiles from their local flight, the own
 * character from the predictor (or the server while dead), the camera following it, and the fair
 * view for a canvas of `canvasWidth`×`canvasHeight` world units.
 */
export function buildFrame(
  source: FrameSource,
  now: number,
  viewWidth: number,
  viewHeight: number,
  directions: DirectionsMessage,
  aim: { x: number; y: number },
): FrameState {
  const frame = source.frame;
  const dt = frame.now === 0 ? 16 : now - frame.now;
  frame.now = now;
  frame.characters.length = 0;
  frame.projectiles.length = 0;
  source.buffer.sample(now, samples);
  for (const [key, s] of samples) {
    if (!key.startsWith('c:')) continue;
    const c = remoteCharacter(key.slice(2), s);
    if (c.alive) frame.characters.push(c);
  }
  source.remote?.draw(frame.projectiles, source.shots?.claimed);
  source.shots?.draw(frame.projectiles);
  const server = source.serverSelf();
  let focusX = server?.x ?? 0;
  let focusY = server?.y ?? 0;
  // Kill cam: while dead, follow the killer (the server centres your interest on them too).
  frame.following = null;
  if (server && !server.alive && source.killerId !== null) {
    const killer = frame.characters.find((c) => c.id === source.killerId);
    if (killer) {
      frame.following = killer.id;
      focusX = killer.x;
      focusY = killer.y;
    }
  }
  const predictor = source.predictor;
  if (predictor?.active && server?.alive) {
    predictor.pose(pose);
    const stepper = predictor.stepper as CoreStepper;
    const body = stepper.state;
    const dx = pose.x - body.x;
    const dy = pose.y - body.y;
    const circles = stepper.circles.map((c) => ({ x: c.x + dx, y: c.y + dy, r: c.r })) as [
      Circle,
      Circle,
      Circle,
    ];
    frame.characters.push({
      id: source.selfId,
      team: server.team,
      isSelf: true,
      alive: true,
      health: server.health,
      x: pose.x,
      y: pose.y,
      angle: pose.angle,
      circles,
      lookX: aim.x,
      lookY: aim.y,
    });
    focusX = pose.x;
    focusY = pose.y;
  }
  let camera = cameras.get(frame);
  if (!camera) {
    camera = new FollowCamera();
    cameras.set(frame, camera);
  }
  camera.update(focusX, focusY, dt);
  frame.view.x = camera.x;
  frame.view.y = camera.y;
  frame.view.width = viewWidth;
  frame.view.height = viewHeight;
  frame.planets.length = 0;
  for (const p of source.world.planets.values()) frame.planets.push(p);
  frame.lamps.length = 0;
  for (const l of source.world.lamps.values()) frame.lamps.push(l);
  frame.allies = directions.allies.map((d) => d * DEG);
  frame.enemies = directions.enemies.map((d) => d * DEG);
  return frame;
}
