// Minimal SVG line chart of the sweeps (no dependencies): ms per frame against objects and lights.
interface Point {
  axis: 'objects' | 'lights';
  value: number;
  variant: string;
  ms: number;
}

const colors: Record<string, string> = {
  memoised: '#4069a5',
  tiled: '#52a540',
  sdf2d: '#d15652',
  naive: '#888',
};

function panel(points: Point[], axis: Point['axis'], x0: number): string {
  const w = 420;
  const h = 300;
  const ps = points.filter((p) => p.axis === axis);
  if (ps.length === 0) return '';
  const xs = [...new Set(ps.map((p) => p.value))].sort((a, b) => a - b);
  const maxMs = Math.max(...ps.map((p) => p.ms)) * 1.1;
  const px = (v: number) =>
    x0 + 50 + (Math.log(v / xs[0]!) / Math.log(xs[xs.length - 1]! / xs[0]! || 2)) * (w - 70);
  const py = (ms: number) => 20 + (1 - ms / maxMs) * (h - 60);
  let svg = `<text x="${x0 + w / 2}" y="14" text-anchor="middle" font-size="13">ms per frame vs ${axis} (log x)</text>`;
  svg += `<line x1="${x0 + 50}" y1="${h - 40}" x2="${x0 + w - 20}" y2="${h - 40}" stroke="#000"/><line x1="${x0 + 50}" y1="20" x2="${x0 + 50}" y2="${h - 40}" stroke="#000"/>`;
  for (const v of xs)
    svg += `<text x="${px(v)}" y="${h - 24}" text-anchor="middle" font-size="11">${v}</text>`;
  for (let i = 0; i <= 4; i++) {
    const ms = (maxMs * i) / 4;
    svg += `<text x="${x0 + 45}" y="${py(ms) + 4}" text-anchor="end" font-size="11">${ms.toFixed(0)}</text>`;
  }
  const variants = [...new Set(ps.map((p) => p.variant))];
  variants.forEach((v, i) => {
    const line = ps.filter((p) => p.variant === v).sort((a, b) => a.value - b.value);
    svg += `<polyline fill="none" stroke="${colors[v] ?? '#000'}" stroke-width="2" points="${line.map((p) => `${px(p.value)},${py(p.ms)}`).join(' ')}"/>`;
    svg += `<text x="${x0 + 60}" y="${36 + i * 14}" font-size="12" fill="${colors[v] ?? '#000'}">${v}</text>`;
  });
  return svg;
}

export function sweepChart(points: Point[]): string {
  return `<svg xmlns="http://www.w3.org/2000/svg" width="860" height="300" font-family="sans-serif">${panel(points, 'objects', 0)}${panel(points, 'lights', 430)}</svg>`;
}
