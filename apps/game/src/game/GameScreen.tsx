import { useEffect, useRef } from 'react';
import { useServices } from '../app/services-context.js';
import { Announcements } from '../hud/Announcements.js';
import { ConnectionBanner } from '../hud/ConnectionBanner.js';
import { RoundEndCard } from '../hud/RoundEndCard.js';
import { ScoreBar } from '../hud/ScoreBar.js';
import { SettingsPanel } from '../hud/SettingsPanel.js';
import { startRenderLoop } from './render-loop.js';

/** The game: SDF world canvas, 2D overlay, world-anchored HUD, and the React HUD on top. */
export function GameScreen() {
  const services = useServices();
  const rootRef = useRef<HTMLDivElement>(null);
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const overlayRef = useRef<HTMLCanvasElement>(null);
  const hudRef = useRef<HTMLDivElement>(null);
  useEffect(() => {
    const root = rootRef.current;
    const canvas = canvasRef.current;
    const overlay = overlayRef.current;
    const hud = hudRef.current;
    if (!root || !canvas || !overlay || !hud) return;
    return startRenderLoop(services, { root, canvas, overlay, hud });
  }, [services]);
  return (
    <main className="game" aria-label="decla.red game">
      {/* The play field takes pointer, touch and keyboard input; the HUD above it has the controls. */}
      <div ref={rootRef} className="play-field" data-testid="play-field">
        <canvas ref={canvasRef} className="world-canvas" data-testid="world" aria-label="Game world" />
        <canvas ref={overlayRef} className="overlay-canvas" />
        <div ref={hudRef} className="world-hud" aria-hidden="true" />
      </div>
      <ScoreBar />
      <Announcements />
      <RoundEndCard />
      <ConnectionBanner />
      <SettingsPanel />
    </main>
  );
}
