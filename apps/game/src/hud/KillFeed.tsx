import { useGameStore } from '../store/context.js';
import { PlayerName } from './PlayerName.js';

const TEAM_CLASS = ['team-decla', 'team-red'] as const;

/**
 * Who killed whom, newest at the bottom, in team colours: "Ann ✸ killed Bob", the ✸ in the colour
 * of the killer's shots (their team's); your own kills and deaths stand out.
 */
export function KillFeed() {
  const feed = useGameStore((s) => s.killFeed);
  if (feed.length === 0) return null;
  return (
    <ol className="kill-feed" aria-label="Kill feed" aria-live="polite">
      {feed.map((k) => (
        <li key={k.key} className={k.mine ? 'kill mine' : 'kill'}>
          {k.killer && (
            <>
              <span className={TEAM_CLASS[k.killer.team === 1 ? 1 : 0]}>
                <PlayerName name={k.killer.name} isBot={k.killer.isBot} />
              </span>{' '}
              <span className={`kill-icon ${TEAM_CLASS[k.killer.team === 1 ? 1 : 0]}`} aria-hidden="true">
                ✸
              </span>{' '}
              <span className="kill-verb">killed</span>{' '}
            </>
          )}
          <span className={TEAM_CLASS[k.victim.team === 1 ? 1 : 0]}>
            <PlayerName name={k.victim.name} isBot={k.victim.isBot} />
          </span>
          {!k.killer && <span className="kill-verb"> fell</span>}
        </li>
      ))}
    </ol>
  );
}
