import { useGameStore } from '../store/context.js';

/** Round trip above which the ping reads as poor, and server load at which ticks fall behind. */
const POOR_PING_MS = 150;
const BUSY_LOAD = 70;

/**
 * Your ping and the server's tick health in a corner: green, amber when either is poor. In a
 * private room (the server says so to everyone in it) the corner starts with "Private room".
 */
export function NetStatus() {
  const ping = useGameStore((s) => s.net.ping);
  const privateRoom = useGameStore((s) => s.privateRoom);
  const load = useGameStore((s) => s.net.serverLoad);
  const poor = ping > POOR_PING_MS || load > BUSY_LOAD;
  const tick = load > BUSY_LOAD ? 'server busy' : 'server ok';
  return (
    <output className={poor ? 'net-status poor' : 'net-status'} data-testid="net-status">
      {privateRoom && (
        <span className="net-private" data-testid="private-badge">
          Private room ·{' '}
        </span>
      )}
      {ping > 0 ? `${Math.round(ping)} ms` : '— ms'} · {tick}
    </output>
  );
}
