import { useGameStore } from '../store/context.js';

/** Team score bar: each team's share of the score limit, filling from its side. */
export function ScoreBar() {
  const decla = useGameStore((s) => s.round.scores[0]);
  const red = useGameStore((s) => s.round.scores[1]);
  const limit = useGameStore((s) => s.round.scoreLimit);
  const pct = (v: number) => `${Math.min(50, (v / Math.max(1, limit)) * 50)}%`;
  return (
    <section className="score-bar" aria-label={`Score: decla ${decla}, red ${red}, first to ${limit}`}>
      <div className="score-fill score-decla" style={{ width: pct(decla) }} />
      <div className="score-fill score-red" style={{ width: pct(red) }} />
      <span className="score-value score-value-decla" data-testid="score-decla">
        {decla}
      </span>
      <span className="score-value score-value-red" data-testid="score-red">
        {red}
      </span>
    </section>
  );
}
