import { useEffect, useRef } from 'react';
import { Color, SRGBColorSpace, Vector2, WebGLRenderer } from 'three';
import { CircleLight, type Drawable, MetaCircle, SdfRenderer } from 'three-sdf2d';
import { NEUTRAL_RGB, TEAM_RGB } from '../world/palette.js';

const srgb = (rgb: readonly number[]) =>
  new Color().setRGB(rgb[0]! / 255, rgb[1]! / 255, rgb[2]! / 255, SRGBColorSpace);

/** Blobs drifting on Lissajous paths; `phase` keeps them apart. */
const BLOBS = [
  { rgb: TEAM_RGB[0], r: 120, ax: 500, ay: 260, fx: 0.11, fy: 0.07, phase: 0 },
  { rgb: TEAM_RGB[1], r: 100, ax: 450, ay: 300, fx: 0.09, fy: 0.13, phase: 2 },
  { rgb: NEUTRAL_RGB, r: 160, ax: 300, ay: 200, fx: 0.05, fy: 0.08, phase: 4 },
  { rgb: TEAM_RGB[0], r: 60, ax: 600, ay: 150, fx: 0.15, fy: 0.1, phase: 1 },
  { rgb: TEAM_RGB[1], r: 70, ax: 550, ay: 320, fx: 0.07, fy: 0.12, phase: 3 },
];

/**
 * The landing page's animated SDF background (three-sdf2d): team-coloured metaballs merging and
 * parting under two wandering lights. `?still` in the URL freezes it (screenshots).
 */
export function LandingBackground({ onFirstFrame }: { onFirstFrame?: () => void }) {
  const canvasRef = useRef<HTMLCanvasElement>(null);
  useEffect(() => {
    const canvas = canvasRef.current;
    if (!canvas) return;
    let gl: WebGLRenderer;
    try {
      gl = new WebGLRenderer({ canvas, antialias: false });
    } catch {
      // No WebGL: the CSS gradient behind stays, which is a fine landing page too.
      onFirstFrame?.();
      return;
    }
    gl.setPixelRatio(1);
    const sdf = new SdfRenderer(gl, {
      settings: {
        backgroundColor: srgb([150, 90, 120]),
        ambientLight: new Color(0.45, 0.38, 0.5),
        distanceScale: 0.35,
        lightsScale: 0.5,
      },
    });
    const blobs = BLOBS.map((b) => new MetaCircle(new Vector2(), b.r, { color: srgb(b.rgb) }));
    const lights = [
      new CircleLight(new Vector2(), new Color(1, 0.8, 0.6), 600),
      new CircleLight(new Vector2(), new Color(0.5, 0.6, 1), 500),
    ];
    sdf.add(...([...blobs, ...lights] as unknown as Drawable[]));
    const still = new URLSearchParams(window.location.search).has('still');
    let raf = 0;
    let first = true;
    const draw = (ms: number) => {
      const t = still ? 0 : ms / 1000;
      const w = canvas.clientWidth || 1;
      const h = canvas.clientHeight || 1;
      gl.setSize(w, h, false);
      sdf.setSize(w, h);
      // 2000 world units across, centred on the origin.
      const k = 2000 / Math.max(w, h);
      sdf.setViewArea(new Vector2((-w * k) / 2, (-h * k) / 2), new Vector2(w * k, h * k));
      BLOBS.forEach((b, i) => {
        blobs[i]!.center.set(
          b.ax * Math.sin(t * b.fx * 6 + b.phase),
          b.ay * Math.cos(t * b.fy * 6 + b.phase),
        );
      });
      lights[0]!.center.set(600 * Math.cos(t * 0.3), 400 * Math.sin(t * 0.4));
      lights[1]!.center.set(-500 * Math.cos(t * 0.25), 350 * Math.sin(t * 0.35 + 1));
      sdf.render();
      if (first) {
        first = false;
        onFirstFrame?.();
      }
      if (!still) raf = requestAnimationFrame(draw);
    };
    raf = requestAnimationFrame(draw);
    return () => {
      cancelAnimationFrame(raf);
      sdf.dispose();
      gl.dispose();
    };
  }, [onFirstFrame]);
  return <canvas ref={canvasRef} className="landing-background" data-testid="landing-background" />;
}
