import { useGameStore } from '../store/context.js';
import { PlayerName } from './PlayerName.js';

const TEAM_NAMES = ['decla', 'red'] as const;

/** End-of-round card: winner, final scores, best players, countdown to the next world. */
export function RoundEndCard() {
  const round = useGameStore((s) => s.round);
  const players = useGameStore((s) => s.players);
  if (round.phase !== 'ended') return null;
  const best = Object.values(players)
    .sort((a, b) => b.kills - a.kills || a.deaths - b.deaths)
    .slice(0, 5);
  const winner = TEAM_NAMES[round.winner === 1 ? 1 : 0];
  return (
    <section className={`round-end team-${winner}`} aria-labelledby="round-end-title">
      <h2 id="round-end-title">{winner} wins</h2>
      <p className="round-end-score">
        <span className="title-decla">{round.scores[0]}</span> :{' '}
        <span className="title-red">{round.scores[1]}</span>
      </p>
      <ol className="round-end-players">
        {best.map((p) => (
          <li key={p.id} className={`team-${TEAM_NAMES[p.team === 1 ? 1 : 0]}`}>
            <PlayerName name={p.name} isBot={p.isBot} /> — {p.kills} kills, {p.deaths} deaths
          </li>
        ))}
      </ol>
      <p>Next world in {round.nextRoundIn} s</p>
    </section>
  );
}
