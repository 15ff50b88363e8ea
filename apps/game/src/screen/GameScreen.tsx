import { useCallback, useEffect, useRef, useState } from 'react';
import { useServices } from '../app/services-context.js';
import { Announcements } from '../hud/Announcements.js';
import { ConnectionBanner } from '../hud/ConnectionBanner.js';
import { KillFeed } from '../hud/KillFeed.js';
import { NetStatus } from '../hud/NetStatus.js';
import { RoundEndCard } from '../hud/RoundEndCard.js';
import { ScoreBar } from '../hud/ScoreBar.js';
import { Scoreboard } from '../hud/Scoreboard.js';
import { SettingsPanel } from '../hud/SettingsPanel.js';
import { useGameStore } from '../store/context.js';
import { SceneIndex } from '../world/scene-index.js';
import { WorldScene } from '../world/WorldScene.js';
import { GameLoop } from './game-loop.js';

/** The game: react-sdf2d world, 2D overlay, world-anchored HUD, and the React HUD on top. */
export function GameScreen() {
  const services = useServices();
  const rootRef = useRef<HTMLDivElement>(null);
  const overlayRef = useRef<HTMLCanvasElement>(null);
  const hudRef = useRef<HTMLDivElement>(null);
  const minimapRef = useRef<HTMLCanvasElement>(null);
  const [index] = useState(() => new SceneIndex());
  const loopRef = useRef<GameLoop | null>(null);
  const scalesRef = useRef(() => ({ distanceScale: 0, lightsScale: 0, giCascades: 0 }));
  const gi = useGameStore((s) => s.settings.gi);
  useEffect(() => {
    const root = rootRef.current;
    const overlay = overlayRef.current;
    const hud = hudRef.current;
    if (!root || !overlay || !hud) return;
    const minimap = minimapRef.current ?? undefined;
    const loop = new GameLoop(services, { root, overlay, hud, minimap }, index, () => scalesRef.current());
    loopRef.current = loop;
    return () => {
      loop.dispose();
      loopRef.current = null;
    };
  }, [services, index]);
  const onFrame = useCallback(
    (now: number, size: { width: number; height: number }) => loopRef.current?.frame(now, size) ?? null,
    [],
  );
  return (
    <main className="game" aria-label="decla.red game">
      {/* The play field takes pointer, touch and keyboard input; the HUD above it has the controls. */}
      <div ref={rootRef} className="play-field" data-testid="play-field">
        <div className="world-canvas" data-testid="world" role="img" aria-label="Game world">
          <WorldScene index={index} onFrame={onFrame} scalesRef={scalesRef} gi={gi} />
        </div>
        <canvas ref={overlayRef} className="overlay-canvas" />
        <div ref={hudRef} className="world-hud" aria-hidden="true" />
      </div>
      <ScoreBar />
      <Announcements />
      <canvas ref={minimapRef} className="minimap" role="img" aria-label="Minimap" data-testid="minimap" />
      <KillFeed />
      <NetStatus />
      <Scoreboard />
      <RoundEndCard />
      <ConnectionBanner />
      <SettingsPanel />
    </main>
  );
}
