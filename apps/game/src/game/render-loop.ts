import type { Services } from '../app/services.js';
import { renderStats } from '../app/test-hook.js';
import { playEvents } from '../audio/game-feedback.js';
import { InputController } from '../controls/input-controller.js';
import { WorldHud } from '../hud/world-hud.js';
import { fairView, worldToScreen } from '../world/camera.js';
import { SdfWorld } from '../world/sdf-world.js';
import { drawOverlay } from './overlay.js';

/** How often the client reports its frame rate and render scales (server metrics). */
export const STATS_INTERVAL_MS = 15_000;

export interface LoopElements {
  root: HTMLElement;
  canvas: HTMLCanvasElement;
  overlay: HTMLCanvasElement;
  hud: HTMLElement;
}

/**
 * The game's animation loop: read input, advance the session (prediction, interpolation), draw the
 * SDF world, the 2D overlay and the world-anchored HUD, and report frame statistics. Returns stop.
 */
export function startRenderLoop(services: Services, el: LoopElements): () => void {
  const session = services.session;
  if (!session) return () => undefined;
  const world = new SdfWorld(el.canvas);
  const overlay = el.overlay.getContext('2d');
  const hud = new WorldHud(el.hud);
  const input = new InputController(el.root);
  const store = services.store;
  let raf = 0;
  let last = performance.now();
  let statsFrames = 0;
  let statsSince = last;
  let selfScreen = { x: 0, y: 0 };
  let width = 0;
  let height = 0;

  const stopEvents = session.onEvents((events, selfId) => {
    const frame = session.frame;
    const { settings } = store.getState();
    playEvents(events, selfId, services.sound, {
      listenerX: frame.view.x,
      listenerY: frame.view.y,
      canVibrate: settings.vibration && input.usedTouch && typeof navigator.vibrate === 'function',
      vibrate: (ms) => navigator.vibrate(ms),
    });
    for (const e of events) {
      if (e.type === 'shot' && e.shooterId === selfId) renderStats.shotsFired++;
      if (e.type === 'hit' && e.targetId === selfId) renderStats.hitsTaken++;
      if (e.type === 'hit' && e.shooterId === selfId) renderStats.hitsLanded++;
      if (e.type === 'point') store.getState().addPopup(String(e.planetId), e.team, performance.now());
    }
  });

  const tick = (now: number) => {
    raf = requestAnimationFrame(tick);
    const dt = now - last;
    last = now;
    const w = el.canvas.clientWidth;
    const h = el.canvas.clientHeight;
    if (w !== width || h !== height) {
      width = w;
      height = h;
      world.setSize(w, h);
      el.overlay.width = w;
      el.overlay.height = h;
    }
    if (width === 0 || height === 0) return;
    const view = fairView(width, height);
    session.sendView(view.width, view.height);
    const controls = input.read(now, selfScreen);
    const frame = session.update(now, controls, view.width, view.height);
    const self = frame.characters.find((c) => c.isSelf);
    selfScreen = self
      ? worldToScreen(frame.view, width, height, self.x, self.y + 40)
      : { x: width / 2, y: height / 2 };
    const start = performance.now();
    world.render(frame, width, height);
    if (overlay) drawOverlay(overlay, frame, width, height, input.joystick);
    const state = store.getState();
    hud.update(frame, width, height, state.players, state.popups, state.self.team);
    state.prunePopups(now - 2000);
    renderStats.frames++;
    renderStats.lastFrameMs = performance.now() - start;
    renderStats.frameTimes.push(dt);
    if (renderStats.frameTimes.length > 600) renderStats.frameTimes.shift();
    statsFrames++;
    if (now - statsSince >= STATS_INTERVAL_MS) {
      const fps = (statsFrames * 1000) / (now - statsSince);
      const scales = world.scales;
      session.sendStats(fps, scales.distanceScale, scales.lightsScale);
      renderStats.statsSent++;
      statsFrames = 0;
      statsSince = now;
    }
  };
  raf = requestAnimationFrame(tick);
  return () => {
    cancelAnimationFrame(raf);
    stopEvents();
    input.dispose();
    world.dispose();
  };
}
