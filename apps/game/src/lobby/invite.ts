/** Colyseus room ids (nanoid, 9 characters by default): the room code players share. */
const ROOM_CODE = /^[A-Za-z0-9_-]{4,32}$/;

/** A room code as typed or pasted (spaces trimmed; a whole invite link works too), or null. */
export function parseRoomCode(input: string): string | null {
  const text = input.trim();
  if (ROOM_CODE.test(text)) return text;
  try {
    const code = new URL(text).searchParams.get('room');
    return code && ROOM_CODE.test(code) ? code : null;
  } catch {
    return null;
  }
}

/** The room code in a page URL's `?room=` parameter (an invite link), or null. */
export function inviteFromUrl(pageUrl: string): string | null {
  try {
    const code = new URL(pageUrl).searchParams.get('room');
    return code && ROOM_CODE.test(code) ? code : null;
  } catch {
    return null;
  }
}

/** The link that opens this game page on `roomId`'s lobby card, keeping the page's other parameters. */
export function inviteLink(pageUrl: string, roomId: string): string {
  const url = new URL(pageUrl);
  url.hash = '';
  url.searchParams.set('room', roomId);
  return url.toString();
}
