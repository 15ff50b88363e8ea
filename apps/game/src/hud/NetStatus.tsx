import { useGameStore } from '../store/context.js';
import { pingLevel } from './ping-level.js';

/** Server load at which ticks fall behind. */
const BUSY_LOAD = 70;

/**
 * Your ping and the server's tick health in a corner: green while the lag compensation covers
 * your round trip fully (≤ 150 ms), amber above it or when the server is busy, red past the
 * 250 ms rewind bound (ping-level.ts). In a private room (the server says so to everyone in it)
 * the corner starts with "Private room".
 */
export function NetStatus() {
  const ping = useGameStore((s) => s.net.ping);
  const privateRoom = useGameStore((s) => s.privateRoom);
  const load = useGameStore((s) => s.net.serverLoad);
  const level = pingLevel(ping);
  const state = level === 'bad' ? ' bad' : level === 'fair' || load > BUSY_LOAD ? ' poor' : '';
  const tick = load > BUSY_LOAD ? 'server busy' : 'server ok';
  return (
    <output className={`net-status${state}`} data-testid="net-status" data-level={level}>
      {privateRoom && (
        <span className="net-private" data-testid="private-badge">
          Private room ·{' '}
        </span>
      )}
      {ping > 0 ? `${Math.round(ping)} ms` : '— ms'} · {tick}
    </output>
  );
}
