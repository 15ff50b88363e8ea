import { useState } from 'react';
import { useServices } from '../app/services-context.js';
import { inviteLink } from '../lobby/invite.js';
import { useGameStore } from '../store/context.js';

/**
 * The room code and a button that copies the invite link (`?room=<code>`): a friend who opens it
 * lands in the lobby with "Join your friend's room" ready. Without clipboard access the link is
 * shown selected so it can be copied by hand. A private room says so (to the friends who joined it
 * too): it is in no listing, so the code or the link is the only way in.
 */
export function InviteControls() {
  const services = useServices();
  const roomId = services.session?.room.roomId;
  const privateRoom = useGameStore((s) => s.privateRoom);
  const [status, setStatus] = useState<'idle' | 'copied' | 'manual'>('idle');
  if (!roomId) return null;
  const link = inviteLink(window.location.href, roomId);
  const copy = async () => {
    try {
      await navigator.clipboard.writeText(link);
      setStatus('copied');
    } catch {
      setStatus('manual');
    }
  };
  return (
    <div className="invite">
      {privateRoom && (
        <span className="invite-private" data-testid="private-room">
          Private room: only players with the code or link can join
        </span>
      )}
      <span>
        Room code <code data-testid="room-code">{roomId}</code>
      </span>
      <button type="button" onClick={() => void copy()}>
        {status === 'copied' ? 'Link copied' : 'Copy invite link'}
      </button>
      {status === 'manual' && (
        <input aria-label="Invite link" readOnly value={link} onFocus={(e) => e.currentTarget.select()} />
      )}
    </div>
  );
}
