import { useEffect, useRef, useState } from 'react';
import type { SdfFrameStats } from 'three-sdf2d';
import { CodeBlock } from '../CodeBlock.js';
import type { DemoEntry } from '../demos/registry.js';
import { resetReady, signalReady } from '../ready.js';
import { numberParam } from '../router.js';

/** Frames that must be complete (no shader still compiling) before the page reports ready. */
const READY_AFTER_FRAMES = 3;

function stageSize(): { width: number; height: number } {
  // `?w=320&h=200` pins the size (browser tests on a software GPU); otherwise fit the column.
  const width = numberParam('w') ?? Math.min(800, Math.max(280, window.innerWidth - 320));
  return { width, height: numberParam('h') ?? Math.round(width * 0.6) };
}

function describe(ms: number, s: Readonly<SdfFrameStats>): string {
  const lights = s.lightsDrawn + s.lightsCulled;
  return (
    `${ms.toFixed(1)} ms per frame · ${s.shapes} shapes · ${lights} light${lights === 1 ? '' : 's'} · ` +
    `${s.tilesDrawn} tiles (max ${s.maxObjectsPerTile} objects) · ${s.drawCalls} draw calls · ` +
    `distance field ${s.distanceWidth}×${s.distanceHeight}`
  );
}

/** Runs one demo beside its source. */
export function DemoPage({ demo }: { demo: DemoEntry }) {
  const stage = useRef<HTMLDivElement>(null);
  const [source, setSource] = useState('');
  const [status, setStatus] = useState('loading…');
  const [size] = useState(stageSize);

  useEffect(() => {
    let stop: (() => void) | undefined;
    let cancelled = false;
    let complete = 0;
    let frames = 0;
    let last = performance.now();
    let smoothed = 0;
    resetReady();
    void Promise.all([demo.load(), demo.source()]).then(([module, raw]) => {
      if (cancelled || !stage.current) return;
      setSource(raw.default);
      stop = module.default({
        container: stage.current,
        width: size.width,
        height: size.height,
        drawn(stats) {
          const now = performance.now();
          smoothed = smoothed === 0 ? now - last : smoothed * 0.9 + (now - last) * 0.1;
          last = now;
          if (stats.variantsPending === 0 && ++complete === READY_AFTER_FRAMES) signalReady();
          if (++frames % 30 === 1) setStatus(describe(smoothed, stats));
        },
      });
    });
    return () => {
      cancelled = true;
      stop?.();
    };
  }, [demo, size]);

  return (
    <article className="demo">
      <header>
        <h1>{demo.title}</h1>
        <p>{demo.summary}</p>
      </header>
      <div className="demo-grid">
        <figure>
          <div
            ref={stage}
            className="demo-stage"
            role="img"
            aria-label={`${demo.title} demo`}
            style={{ width: size.width, height: size.height }}
          />
          <figcaption aria-live="polite" style={{ maxWidth: size.width }}>
            {status}
          </figcaption>
        </figure>
        <CodeBlock
          code={source}
          language={demo.file.endsWith('.tsx') ? 'tsx' : 'ts'}
          title={`apps/docs/src/demos/${demo.file}`}
        />
      </div>
    </article>
  );
}
