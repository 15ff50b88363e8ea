import { useGameStore } from '../store/context.js';

/** Shown while the connection is being restored, or when the server announced a restart. */
export function ConnectionBanner() {
  const connection = useGameStore((s) => s.connection);
  if (connection === 'restarting') {
    return (
      <div className="connection-banner" role="alert" data-testid="restarting">
        Server restarting — join again in a moment
      </div>
    );
  }
  if (connection !== 'reconnecting') return null;
  return (
    <div className="connection-banner" role="alert" data-testid="reconnecting">
      Connection lost — reconnecting…
    </div>
  );
}
