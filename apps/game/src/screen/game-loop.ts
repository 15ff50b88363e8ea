import type { Services } from '../app/services.js';
import { playEvents } from '../audio/game-feedback.js';
import { InputController } from '../controls/input-controller.js';
import { fairView, worldToScreen } from '../frame/camera.js';
import type { FrameState } from '../frame/frame.js';
import { MinimapView } from '../hud/minimap.js';
import { WorldHud } from '../hud/world-hud.js';
import { KILL_FEED_MS } from '../store/game-store.js';
import type { SceneIndex } from '../world/scene-index.js';
import type { LayerStats } from '../world/WorldScene.js';
import { drawOverlay } from './overlay.js';

/** How often the client reports its frame rate and render scales (server metrics). */
export const STATS_INTERVAL_MS = 15_000;
const FIRST_STATS_MS = 2000;

export interface LoopElements {
  root: HTMLElement;
  overlay: HTMLCanvasElement;
  hud: HTMLElement;
  minimap?: HTMLCanvasElement | undefined;
}

/** The minimap redraws at this interval, ms (it moves slowly; no need for every frame). */
const MINIMAP_MS = 100;

/**
 * The game's per-frame work, called by the world scene before it renders: read input, advance the
 * session (prediction, interpolation), index the frame for the drawables, draw the 2D overlay and
 * the world-anchored HUD, and report frame statistics every 15 s.
 */
export class GameLoop {
  private readonly overlay: CanvasRenderingContext2D | null;
  private readonly hud: WorldHud;
  private readonly minimap: MinimapView | null;
  private minimapAt = -Infinity;
  private readonly input: InputController;
  private readonly stopEvents: () => void;
  private last = performance.now();
  private statsFrames = 0;
  private statsReports = 0;
  private statsSince = performance.now();
  private selfScreen = { x: 0, y: 0 };
  private width = 0;
  private height = 0;

  constructor(
    private readonly services: Services,
    private readonly el: LoopElements,
    private readonly index: SceneIndex,
    private readonly scales: () => LayerStats,
  ) {
    this.overlay = el.overlay.getContext('2d');
    this.hud = new WorldHud(el.hud);
    this.minimap = el.minimap ? new MinimapView(el.minimap) : null;
    this.input = new InputController(el.root);
    const session = services.session;
    const store = services.store;
    this.stopEvents =
      session?.onEvents((events, selfId) => {
        const frame = session.frame;
        const { settings } = store.getState();
        playEvents(events, selfId, services.sound, {
          listenerX: frame.view.x,
          listenerY: frame.view.y,
          canVibrate: settings.vibration && this.input.usedTouch && typeof navigator.vibrate === 'function',
          vibrate: (ms) => navigator.vibrate(ms),
        });
        services.frameStats.countEvents(events, selfId);
        for (const e of events) {
          if (e.type === 'point') store.getState().addPopup(String(e.planetId), e.team, performance.now());
          if (e.type === 'kill') store.getState().killed(e.killerId, e.victimId, selfId, performance.now());
        }
      }) ?? (() => undefined);
  }

  /** One frame at `now` for a canvas of `size` CSS px; returns the frame to draw. */
  frame(now: number, size: { width: number; height: number }): FrameState | null {
    const session = this.services.session;
    if (!session || size.width === 0 || size.height === 0) return null;
    const dt = now - this.last;
    this.last = now;
    if (size.width !== this.width || size.height !== this.height) {
      this.width = size.width;
      this.height = size.height;
      this.el.overlay.width = size.width;
      this.el.overlay.height = size.height;
    }
    const { width, height } = this;
    const view = fairView(width, height);
    session.sendView(view.width, view.height, now);
    const controls = this.input.read(now, this.selfScreen);
    const frame = session.update(now, controls, view.width, view.height);
    this.index.update(frame);
    const self = frame.characters.find((c) => c.isSelf);
    this.selfScreen = self
      ? worldToScreen(frame.view, width, height, self.x, self.y + 40)
      : { x: width / 2, y: height / 2 };
    const start = performance.now();
    if (this.overlay) drawOverlay(this.overlay, frame, width, height, this.input.joystick);
    const state = this.services.store.getState();
    this.hud.update(frame, width, height, state.players, state.popups, state.self.team);
    if (this.minimap && now - this.minimapAt >= MINIMAP_MS) {
      this.minimapAt = now;
      this.minimap.draw({
        world: session.roundWorld(),
        data: session.minimap,
        self: self ? { x: self.x, y: self.y } : null,
        team: state.self.team,
        view: frame.view,
      });
    }
    state.prunePopups(now - 2000);
    state.pruneKillFeed(now - KILL_FEED_MS);
    this.services.frameStats.recordFrame(dt, performance.now() - start, this.scales().giCascades);
    this.statsFrames++;
    // The first report comes after 2 s so the scoreboard shows your ping early; then every 15 s.
    const due = this.statsReports === 0 ? FIRST_STATS_MS : STATS_INTERVAL_MS;
    if (now - this.statsSince >= due) {
      const fps = (this.statsFrames * 1000) / (now - this.statsSince);
      const { distanceScale, lightsScale } = this.scales();
      session.sendStats(fps, distanceScale, lightsScale);
      this.services.frameStats.reportSent();
      this.statsReports++;
      this.statsFrames = 0;
      this.statsSince = now;
    }
    return frame;
  }

  dispose(): void {
    this.stopEvents();
    this.input.dispose();
  }
}
