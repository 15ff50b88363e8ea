import { isFull, phaseLabel, type RoomListing } from './rooms.js';

interface RoomListProps {
  rooms: readonly RoomListing[] | null;
  canJoin: boolean;
  onJoin(roomId: string): void;
}

/**
 * Live room cards: name, connected players/limit (and, apart, players in their reconnect window:
 * "1 reconnecting"), round phase, join.
 */
export function RoomList({ rooms, canJoin, onJoin }: RoomListProps) {
  if (rooms === null) return <p className="room-list-empty">Looking for rooms…</p>;
  if (rooms.length === 0) return <p className="room-list-empty">No rooms yet — quick play opens one.</p>;
  return (
    <ul className="room-list" aria-label="Rooms">
      {rooms.map((room) => {
        const full = isFull(room);
        const away = room.reconnecting ?? 0;
        return (
          <li key={room.roomId} className="room-card" data-room-id={room.roomId}>
            <div className="room-name">{room.name}</div>
            <div className="room-players">
              {room.players}/{room.playerLimit} players
              {away > 0 && <span className="room-reconnecting"> · {away} reconnecting</span>}
            </div>
            <div className="room-phase">{phaseLabel(room)}</div>
            <button
              type="button"
              className="room-join"
              disabled={!canJoin || full}
              aria-label={`Join ${room.name} (${room.players} of ${room.playerLimit} players)`}
              onClick={() => onJoin(room.roomId)}
            >
              {full ? 'Full' : 'Join'}
            </button>
          </li>
        );
      })}
    </ul>
  );
}
