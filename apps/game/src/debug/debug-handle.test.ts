import { describe, expect, it } from 'vitest';
import { DEBUG_STORAGE_KEY, debugRequested } from './debug-handle.js';

const storage = (value: string | null) => ({
  getItem: (key: string) => (key === DEBUG_STORAGE_KEY ? value : null),
});

describe('debugRequested', () => {
  it('is off by default', () => {
    expect(debugRequested('https://play.example/?still&room=abcd', storage(null))).toBe(false);
    expect(debugRequested('https://play.example/', null)).toBe(false);
  });

  it('is on with ?debug in the URL or the localStorage flag', () => {
    expect(debugRequested('https://play.example/?debug', null)).toBe(true);
    expect(debugRequested('https://play.example/?still&debug=1', storage(null))).toBe(true);
    expect(debugRequested('https://play.example/', storage('1'))).toBe(true);
    expect(debugRequested('https://play.example/', storage('0'))).toBe(false);
  });

  it('falls back to the query when storage throws', () => {
    const blocked = {
      getItem: () => {
        throw new Error('blocked');
      },
    };
    expect(debugRequested('https://play.example/', blocked)).toBe(false);
  });
});
