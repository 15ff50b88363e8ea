/** One measured point: x = object count, y = frame time in ms. */
export interface Point {
  readonly x: number;
  readonly y: number;
}

export interface Series {
  readonly name: string;
  readonly color: string;
  readonly points: readonly Point[];
}

const W = 640;
const H = 320;
const PAD = { left: 52, right: 16, top: 16, bottom: 40 };

/** 1, 2, 5 × 10ⁿ steps: round tick values whatever the range. */
function niceStep(range: number, ticks: number): number {
  const raw = range / ticks;
  const power = 10 ** Math.floor(Math.log10(raw));
  const unit = [1, 2, 5, 10].find((m) => m * power >= raw) ?? 10;
  return unit * power;
}

/** Line chart in inline SVG, x on a log scale (object counts double from step to step). */
export function Chart({
  series,
  xLabel,
  yLabel,
}: {
  series: readonly Series[];
  xLabel: string;
  yLabel: string;
}) {
  const all = series.flatMap((s) => s.points);
  const xs = all.map((p) => p.x);
  const xMin = Math.log10(Math.min(...xs, 100));
  const xMax = Math.log10(Math.max(...xs, 1000));
  const yStep = niceStep(Math.max(...all.map((p) => p.y), 1), 5);
  const yMax = Math.ceil(Math.max(...all.map((p) => p.y), 1) / yStep) * yStep;
  const px = (x: number) =>
    PAD.left + ((Math.log10(x) - xMin) / (xMax - xMin || 1)) * (W - PAD.left - PAD.right);
  const py = (y: number) => H - PAD.bottom - (y / yMax) * (H - PAD.top - PAD.bottom);
  const yTicks = Array.from({ length: Math.round(yMax / yStep) + 1 }, (_, i) => i * yStep);
  const xTicks = [...new Set(xs)].sort((a, b) => a - b);

  return (
    <svg
      className="chart"
      viewBox={`0 0 ${W} ${H}`}
      width={W}
      role="img"
      aria-label={`${yLabel} against ${xLabel}`}
    >
      {yTicks.map((y) => (
        <g key={y}>
          <line x1={PAD.left} x2={W - PAD.right} y1={py(y)} y2={py(y)} stroke="#3a3752" />
          <text x={PAD.left - 6} y={py(y) + 4} textAnchor="end">
            {Number(y.toPrecision(3))}
          </text>
        </g>
      ))}
      {xTicks.map((x) => (
        <text key={x} x={px(x)} y={H - PAD.bottom + 16} textAnchor="middle">
          {x}
        </text>
      ))}
      <text x={(W + PAD.left) / 2} y={H - 6} textAnchor="middle">
        {xLabel}
      </text>
      <text x={14} y={H / 2} textAnchor="middle" transform={`rotate(-90 14 ${H / 2})`}>
        {yLabel}
      </text>
      {series.map((s, i) => (
        <g key={s.name}>
          <polyline
            fill="none"
            stroke={s.color}
            strokeWidth={2}
            points={s.points.map((p) => `${px(p.x)},${py(p.y)}`).join(' ')}
          />
          {s.points.map((p) => (
            <circle key={p.x} cx={px(p.x)} cy={py(p.y)} r={3} fill={s.color} />
          ))}
          <rect x={PAD.left + 10} y={PAD.top + 4 + i * 16} width={10} height={10} fill={s.color} />
          <text x={PAD.left + 26} y={PAD.top + 13 + i * 16}>
            {s.name}
          </text>
        </g>
      ))}
    </svg>
  );
}
