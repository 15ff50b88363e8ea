import { useGameStore } from '../store/context.js';

/** Shown while the connection is being restored. */
export function ConnectionBanner() {
  const connection = useGameStore((s) => s.connection);
  if (connection !== 'reconnecting') return null;
  return (
    <div className="connection-banner" role="alert" data-testid="reconnecting">
      Connection lost — reconnecting…
    </div>
  );
}
