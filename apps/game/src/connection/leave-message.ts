import { CloseCode } from '@colyseus/sdk';

/** What the lobby says after the room closed with `code`. */
export function leaveMessage(code: number): string {
  if (code === CloseCode.SERVER_SHUTDOWN) return 'The server is restarting. Join again in a moment.';
  if (code === CloseCode.FAILED_TO_RECONNECT) {
    return 'Connection lost and could not be restored. Join again to keep playing.';
  }
  return `You left the room (code ${code}).`;
}
