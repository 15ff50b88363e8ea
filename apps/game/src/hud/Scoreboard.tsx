import { useEffect } from 'react';
import { useGameStore } from '../store/context.js';
import type { PlayerEntry } from '../store/game-store.js';
import { PlayerName } from './PlayerName.js';

const TEAMS = [
  { team: 0, name: 'decla', className: 'team-decla' },
  { team: 1, name: 'red', className: 'team-red' },
] as const;

function byScore(a: PlayerEntry, b: PlayerEntry): number {
  return b.kills - a.kills || b.captures - a.captures || a.deaths - b.deaths || a.name.localeCompare(b.name);
}

/** Holds the scoreboard open while Tab is down (desktop); the button toggles it (phones). */
function useTabKey(show: (open: boolean) => void): void {
  useEffect(() => {
    const key = (open: boolean) => (e: KeyboardEvent) => {
      if (e.key !== 'Tab' || e.altKey || e.ctrlKey || e.metaKey) return;
      // In game, Tab is the scoreboard, not focus navigation (focus stays usable in the lobby).
      e.preventDefault();
      if (!e.repeat) show(open);
    };
    const down = key(true);
    const up = key(false);
    const blur = () => show(false);
    window.addEventListener('keydown', down);
    window.addEventListener('keyup', up);
    window.addEventListener('blur', blur);
    return () => {
      window.removeEventListener('keydown', down);
      window.removeEventListener('keyup', up);
      window.removeEventListener('blur', blur);
    };
  }, [show]);
}

/** Both teams: name, kills, deaths, captures and ping; your line highlighted. */
export function Scoreboard() {
  const open = useGameStore((s) => s.scoreboardOpen);
  const players = useGameStore((s) => s.players);
  const selfId = useGameStore((s) => s.self.id);
  const show = useGameStore((s) => s.showScoreboard);
  useTabKey(show);
  const all = Object.values(players);
  return (
    <>
      <button
        type="button"
        className="scoreboard-button"
        aria-expanded={open}
        aria-controls="scoreboard"
        onClick={() => show()}
      >
        Scores
      </button>
      {open && (
        <section id="scoreboard" className="scoreboard" aria-label="Scoreboard">
          {TEAMS.map(({ team, name, className }) => (
            <table key={team} className={className}>
              <caption>{name}</caption>
              <thead>
                <tr>
                  <th scope="col">name</th>
                  <th scope="col">kills</th>
                  <th scope="col">deaths</th>
                  <th scope="col">captures</th>
                  <th scope="col">ping</th>
                </tr>
              </thead>
              <tbody>
                {all
                  .filter((p) => (p.team === 1 ? 1 : 0) === team)
                  .sort(byScore)
                  .map((p) => (
                    <tr key={p.id} className={p.id === selfId ? 'self' : undefined}>
                      <th scope="row">
                        <PlayerName name={p.name} isBot={p.isBot} />
                      </th>
                      <td>{p.kills}</td>
                      <td>{p.deaths}</td>
                      <td>{p.captures}</td>
                      <td>{p.isBot ? 'bot' : p.ping > 0 ? p.ping : '—'}</td>
                    </tr>
                  ))}
              </tbody>
            </table>
          ))}
        </section>
      )}
    </>
  );
}
