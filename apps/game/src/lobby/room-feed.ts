import { parseListings, type RoomListing } from './rooms.js';

/**
 * Keeps the room list live: the server's `/rooms/stream` server-sent events, falling back to polling
 * `/rooms` every 3 s when the stream is unavailable. Returns a stop function.
 */
export function watchRooms(
  serverUrl: string,
  onRooms: (rooms: RoomListing[]) => void,
  onError: (message: string | null) => void,
): () => void {
  let stopped = false;
  let timer: ReturnType<typeof setTimeout> | undefined;
  let source: EventSource | null = null;

  const poll = async () => {
    try {
      const response = await fetch(`${serverUrl}/rooms`);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      if (!stopped) {
        onRooms(parseListings(await response.json()));
        onError(null);
      }
    } catch {
      if (!stopped) onError('Cannot reach the server; retrying…');
    }
    if (!stopped) timer = setTimeout(poll, 3000);
  };

  if (typeof EventSource === 'function') {
    source = new EventSource(`${serverUrl}/rooms/stream`);
    source.addEventListener('rooms', (event) => {
      try {
        onRooms(parseListings(JSON.parse((event as MessageEvent<string>).data)));
        onError(null);
      } catch {
        // A malformed event is skipped; the next one replaces it.
      }
    });
    source.onerror = () => {
      // The stream failed (old server, proxy): close it and poll instead.
      source?.close();
      source = null;
      if (!stopped && timer === undefined) void poll();
    };
  } else {
    void poll();
  }

  return () => {
    stopped = true;
    source?.close();
    if (timer !== undefined) clearTimeout(timer);
  };
}
