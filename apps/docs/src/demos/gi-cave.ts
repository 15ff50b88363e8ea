import { Color, Vector2, WebGLRenderer } from 'three';
import {
  Circle,
  createNoiseTexture,
  Hexagon,
  InvertedTunnel,
  runSdfAnimation,
  SdfRenderer,
} from 'three-sdf2d';
import type { DemoHost } from './types.js';

// A cave lit only by global illumination: a swinging lantern (an emissive circle) and a few
// glowing crystals. No light sources at all: the light, its soft shadows and the warm bounce off
// the rock all come from the radiance cascades.
export default function giCave({ container, width, height, drawn }: DemoHost): () => void {
  const renderer = new WebGLRenderer();
  renderer.setSize(width, height);
  container.append(renderer.domElement);

  const noise = createNoiseTexture(renderer, { scale: 15, amplitude: 1 });
  const sdf = new SdfRenderer(renderer, {
    settings: {
      textures: { noiseTexture: noise.texture },
      globalIllumination: true,
      giBounce: 0.7,
      // Temporal accumulation damps the flame's flicker; the swinging lantern leaves no trail.
      giTemporal: 0.5,
      ambientLight: new Color(0.015, 0.012, 0.012),
      backgroundColor: new Color(0.55, 0.5, 0.45),
    },
  });
  if (!sdf.giAvailable) console.warn('gi-cave: no float render targets, GI is off');
  const viewWidth = 1200;
  const viewHeight = (viewWidth * height) / width;
  sdf.setViewArea(new Vector2(0, 0), new Vector2(viewWidth, viewHeight));

  // The cave: tapered tunnels along a winding path, carved out of warm rock.
  const path = Array.from(
    { length: 9 },
    (_, i) => new Vector2(-80 + i * 170, viewHeight * (0.5 + 0.22 * Math.sin(i * 1.3))),
  );
  for (let i = 0; i + 1 < path.length; i++) {
    const r0 = 95 + 30 * Math.sin(i * 2.1);
    const r1 = 95 + 30 * Math.sin((i + 1) * 2.1);
    sdf.add(new InvertedTunnel(path[i], path[i + 1], r0, r1, { color: 0xb08060, noiseAmplitude: 24 }));
  }

  // The lantern: a small hot emitter on a rope that swings.
  const lantern = new Circle(new Vector2(), 9, {
    color: 0xffe0b0,
    emission: new Color(1, 0.62, 0.28),
    emissionIntensity: 6,
  });
  // Crystals in the rock give off a cold light of their own.
  const crystals = [0.18, 0.46, 0.74, 0.93].map(
    (t, i) =>
      new Hexagon(new Vector2(t * viewWidth, viewHeight * (i % 2 ? 0.2 : 0.8)), 14, {
        color: 0x99ccff,
        emission: new Color(0.25, 0.6, 1),
        emissionIntensity: 2.5,
      }),
  );
  sdf.add(lantern, ...crystals);

  sdf.addEventListener('render', ({ stats }) => drawn(stats));
  const animation = runSdfAnimation(sdf, ({ time }) => {
    // Walk along the cave and swing; the flame flickers.
    const t = (0.5 + 0.4 * Math.sin(time * 0.2)) * (path.length - 1);
    const i = Math.min(path.length - 2, Math.floor(t));
    const a = path[i]!;
    const b = path[i + 1]!;
    lantern.center.lerpVectors(a, b, t - i);
    lantern.center.y += 25 * Math.sin(time * 2.2);
    lantern.emissionIntensity = 6 * (0.9 + 0.1 * Math.sin(time * 13) * Math.sin(time * 7.3));
  });

  return () => {
    animation.stop();
    noise.dispose();
    sdf.dispose();
    renderer.dispose();
    renderer.domElement.remove();
  };
}
