import { useEffect, useRef, useState } from 'react';
import { resetReady, signalReady } from '../ready.js';
import { numberParam } from '../router.js';
import { Chart, type Series } from './Chart.js';
import { type BenchResult, runBenchmark } from './run.js';

const COLORS = ['#d15652', '#4069a5', '#52a540', '#c9a227'];
/** Canvas sizes to pick from; 2560×1080 is the thesis' measurement size. */
const SIZES = ['640x360', '1280x720', '1920x1080', '2560x1080'];

/** `?counts=50,200` etc. override the defaults (the browser test runs a tiny benchmark). */
function listParam(name: string, fallback: number[]): number[] {
  const raw = new URLSearchParams(window.location.search).get(name);
  const values =
    raw
      ?.split(',')
      .map(Number)
      .filter((n) => Number.isInteger(n) && n > 0) ?? [];
  return values.length > 0 ? values : fallback;
}

/** Runs the renderer in the reader's browser and charts frame time against object count. */
export function BenchmarkPage() {
  const host = useRef<HTMLDivElement>(null);
  const abort = useRef<AbortController | null>(null);
  const [results, setResults] = useState<BenchResult[]>([]);
  const [progress, setProgress] = useState('Not started.');
  const [gpu, setGpu] = useState('');
  const [running, setRunning] = useState(false);
  const [size, setSize] = useState(() => `${numberParam('w') ?? 640}x${numberParam('h') ?? 360}`);

  const start = () => {
    if (!host.current) return;
    abort.current?.abort();
    const controller = new AbortController();
    abort.current = controller;
    setResults([]);
    setRunning(true);
    resetReady();
    runBenchmark(host.current, {
      width: Number(size.split('x')[0]),
      height: Number(size.split('x')[1]),
      counts: listParam('counts', [100, 250, 500, 1000, 2000, 4000, 8000]),
      lightCounts: listParam('lights', [2, 8]),
      frames: numberParam('frames') ?? 30,
      signal: controller.signal,
      onResult: (r) => setResults((previous) => [...previous, r]),
      onProgress: setProgress,
    })
      .then((name) => {
        if (controller.signal.aborted) return;
        setGpu(name);
        setProgress('Done.');
        signalReady();
      })
      .finally(() => setRunning(false));
  };

  // `?autorun=1` starts at once; leaving the page stops a run.
  useEffect(() => {
    if (new URLSearchParams(window.location.search).has('autorun')) start();
    else signalReady();
    return () => abort.current?.abort();
  }, []);

  const lightCounts = [...new Set(results.map((r) => r.lights))];
  const series: Series[] = lightCounts.map((lights, i) => ({
    name: `${lights} lights`,
    color: COLORS[i % COLORS.length]!,
    points: results.filter((r) => r.lights === lights).map((r) => ({ x: r.objects, y: r.medianMs })),
  }));

  return (
    <article>
      <div className="prose">
        <h1>Benchmark</h1>
        <p>
          Renders scenes of random circles in your browser and measures the median time of a frame — the
          distance pass, the lighting pass and a one-pixel read-back that waits for the GPU to finish — for a
          growing number of objects, with 2 and 8 lights, at the default settings (distance field at half
          resolution, shadows at half the lighting resolution, 16 shadow steps, 8×8 tiles), one pixel per CSS
          pixel. The thesis measured sdf-2d at 1.85 ms for 200 objects and 2 lights at 2560×1080 on an RX 590.
          The full-size canvas is shown scaled down.
        </p>
        <p>
          <label>
            Canvas{' '}
            <select value={size} disabled={running} onChange={(e) => setSize(e.target.value)}>
              {[...new Set([size, ...SIZES])].map((s) => (
                <option key={s} value={s}>
                  {s.replace('x', '×')}
                </option>
              ))}
            </select>
          </label>{' '}
          <button type="button" onClick={start} disabled={running}>
            {running ? 'Running…' : results.length > 0 ? 'Run again' : 'Run benchmark'}
          </button>{' '}
          <span className="bench-status" aria-live="polite">
            {progress}
          </span>
        </p>
      </div>
      <div ref={host} className="demo-stage bench-stage" />
      {gpu ? <p className="bench-status">GPU: {gpu}</p> : null}
      {results.length > 0 ? (
        <>
          <Chart series={series} xLabel="objects (log scale)" yLabel="frame time, ms (median)" />
          <table>
            <thead>
              <tr>
                <th>objects</th>
                <th>lights</th>
                <th>median ms</th>
                <th>p90 ms</th>
                <th>objects / tile (mean, max)</th>
                <th>draw calls</th>
              </tr>
            </thead>
            <tbody>
              {results.map((r) => (
                <tr key={`${r.lights}-${r.objects}`}>
                  <td>{r.objects}</td>
                  <td>{r.lights}</td>
                  <td>{r.medianMs.toFixed(2)}</td>
                  <td>{r.p90Ms.toFixed(2)}</td>
                  <td>
                    {r.objectsPerTile.toFixed(1)}, {r.maxObjectsPerTile}
                  </td>
                  <td>{r.drawCalls}</td>
                </tr>
              ))}
            </tbody>
          </table>
        </>
      ) : null}
    </article>
  );
}
