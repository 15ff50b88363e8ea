import { useGameStore } from '../store/context.js';

const TEAM_NAMES = ['decla', 'red'] as const;

/** Centre announcements: the round's winner, and the respawn countdown while you are down. */
export function Announcements() {
  const phase = useGameStore((s) => s.round.phase);
  const winner = useGameStore((s) => s.round.winner);
  const alive = useGameStore((s) => s.self.alive);
  const respawnIn = useGameStore((s) => s.self.respawnIn);
  const joined = useGameStore((s) => s.self.id !== null && s.players[s.self.id] !== undefined);
  const watching = useGameStore((s) => (s.self.watching ? s.players[s.self.watching]?.name : undefined));
  let text: string | null = null;
  if (phase === 'ended' && winner >= 0) text = `${TEAM_NAMES[winner === 1 ? 1 : 0]} won the round`;
  else if (joined && !alive) {
    text = respawnIn > 0 ? `Reviving in ${respawnIn}` : 'Reviving…';
    if (watching) text += ` · watching ${watching}`;
  }
  return (
    <div className="announcement" role="status" aria-live="polite">
      {text}
    </div>
  );
}
