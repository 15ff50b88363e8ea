import type { Logger } from './logger.js';

/**
 * SIGTERM/SIGINT → `close()` (which drains within its own deadline) → exit 0. A second signal
 * while draining exits at once with 1. Returns the function that removes the handlers.
 */
export function exitOnSignals(
  close: () => Promise<boolean>,
  logger: Logger,
  exit: (code: number) => void = (code) => process.exit(code),
): () => void {
  let stopping = false;
  const onSignal = (signal: NodeJS.Signals) => {
    if (stopping) {
      logger.warn({ signal }, 'second signal: exiting without waiting');
      exit(1);
      return;
    }
    stopping = true;
    logger.info({ signal }, 'shutting down: no new seats, telling players, closing rooms');
    void close().then(
      () => exit(0),
      () => exit(0),
    );
  };
  process.on('SIGTERM', onSignal);
  process.on('SIGINT', onSignal);
  return () => {
    process.off('SIGTERM', onSignal);
    process.off('SIGINT', onSignal);
  };
}
