import { asError, type Logger, serverLogger } from './logger.js';

/**
 * Keeps the process serving when one room or request fails where nobody awaited it: an unhandled
 * rejection or an uncaught exception is logged (with its stack) and counted, never fatal. Colyseus'
 * own guard would shut the whole server down instead, so the server passes `gracefullyShutdown: false`.
 * Returns the function that removes the handlers.
 */
export function installProcessGuard(
  logger: Logger = serverLogger(),
  onFault: (kind: 'unhandledRejection' | 'uncaughtException') => void = () => {},
): () => void {
  const onRejection = (reason: unknown) => {
    onFault('unhandledRejection');
    logger.error({ err: asError(reason), event: 'unhandledRejection' }, 'unhandled rejection (kept running)');
  };
  const onException = (error: Error) => {
    onFault('uncaughtException');
    logger.error({ err: error, event: 'uncaughtException' }, 'uncaught exception (kept running)');
  };
  process.on('unhandledRejection', onRejection);
  process.on('uncaughtException', onException);
  return () => {
    process.off('unhandledRejection', onRejection);
    process.off('uncaughtException', onException);
  };
}
