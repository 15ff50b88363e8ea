/** localStorage access that survives private mode and quota errors (the game still runs, unsaved). */

const PREFIX = 'decla.red/';

export function readStored(key: string): string | null {
  try {
    return globalThis.localStorage?.getItem(PREFIX + key) ?? null;
  } catch {
    return null;
  }
}

export function writeStored(key: string, value: string): void {
  try {
    globalThis.localStorage?.setItem(PREFIX + key, value);
  } catch {
    // Storage unavailable: the value lives for this session only.
  }
}
