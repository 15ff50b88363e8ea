import { useCallback, useEffect, useMemo, useState } from 'react';
import { useServices } from '../app/services-context.js';
import { useGameStore } from '../store/context.js';
import { inviteFromUrl, parseRoomCode } from './invite.js';
import { LandingBackground } from './LandingBackground.js';
import { NameField, useNameValid } from './NameField.js';
import { RoomList } from './RoomList.js';
import { watchRooms } from './room-feed.js';
import { bestRoom, type RoomListing } from './rooms.js';

/** Landing page: background, name, live rooms, join and quick play. */
export function Lobby() {
  const services = useServices();
  const [rooms, setRooms] = useState<RoomListing[] | null>(null);
  const [feedError, setFeedError] = useState<string | null>(null);
  const message = useGameStore((s) => s.lobbyMessage);
  const connecting = useGameStore((s) => s.connection === 'connecting');
  const nameValid = useNameValid();
  const canJoin = nameValid && !connecting;
  // An invite link (?room=<code>) puts the friend's room first.
  const invite = useMemo(() => inviteFromUrl(window.location.href), []);
  const [code, setCode] = useState('');
  const typed = parseRoomCode(code);

  useEffect(() => watchRooms(services.serverUrl, setRooms, setFeedError), [services.serverUrl]);

  const join = (roomId: string | null) => {
    services.sound.unlock();
    services.sound.click();
    void services.join(roomId);
  };
  const quickPlay = () => join(bestRoom(rooms ?? [])?.roomId ?? null);
  const createPrivate = () => {
    services.sound.unlock();
    services.sound.click();
    void services.createPrivate();
  };
  const onFirstFrame = useCallback(() => {
    (window as unknown as { __ready?: boolean }).__ready = true;
  }, []);

  return (
    <main className="lobby">
      <LandingBackground onFirstFrame={onFirstFrame} />
      <section className="lobby-panel" aria-labelledby="lobby-title">
        <h1 id="lobby-title" className="title">
          <span className="title-decla">decla</span>.<span className="title-red">red</span>
        </h1>
        <p className="tagline">Two teams. Many planets. Hold them.</p>
        <NameField />
        {invite && (
          <button type="button" className="quick-play" disabled={!canJoin} onClick={() => join(invite)}>
            {connecting ? 'Joining…' : "Join your friend's room"}
          </button>
        )}
        <button
          type="button"
          className={invite ? 'quick-play secondary' : 'quick-play'}
          disabled={!canJoin}
          onClick={quickPlay}
        >
          {connecting && !invite ? 'Joining…' : 'Quick play'}
        </button>
        <form
          className="code-join"
          onSubmit={(e) => {
            e.preventDefault();
            if (typed && canJoin) join(typed);
          }}
        >
          <label>
            Room code
            <input
              value={code}
              onChange={(e) => setCode(e.target.value)}
              autoComplete="off"
              spellCheck={false}
            />
          </label>
          <button type="submit" className="code-join-submit" disabled={!canJoin || !typed}>
            Join
          </button>
        </form>
        <button type="button" className="private-room" disabled={!canJoin} onClick={createPrivate}>
          Create private room
        </button>
        {message && (
          <p className="lobby-message" role="status">
            {message}
          </p>
        )}
        <h2 className="rooms-title">Rooms</h2>
        {feedError && <p className="field-error">{feedError}</p>}
        <RoomList rooms={rooms} canJoin={canJoin} onJoin={(id) => join(id)} />
      </section>
    </main>
  );
}
