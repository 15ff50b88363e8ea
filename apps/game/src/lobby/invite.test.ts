import { describe, expect, it } from 'vitest';
import { inviteFromUrl, inviteLink, parseRoomCode } from './invite.js';

describe('invites', () => {
  it('make a link that carries the room code and read it back', () => {
    const link = inviteLink('https://play.example/game/?still#x', 'aB3_dE-9f');
    expect(link).toBe('https://play.example/game/?still=&room=aB3_dE-9f');
    expect(inviteFromUrl(link)).toBe('aB3_dE-9f');
    expect(inviteFromUrl('https://play.example/')).toBeNull();
    expect(inviteFromUrl('https://play.example/?room=%3Cscript%3E')).toBeNull();
  });

  it('accept a typed code or a pasted link, refuse anything else', () => {
    expect(parseRoomCode('  aB3dE9fGh ')).toBe('aB3dE9fGh');
    expect(parseRoomCode('https://x.example/?room=aB3dE9fGh')).toBe('aB3dE9fGh');
    expect(parseRoomCode('ab')).toBeNull();
    expect(parseRoomCode('room code!')).toBeNull();
    expect(parseRoomCode('https://x.example/?room=../../etc')).toBeNull();
  });
});
