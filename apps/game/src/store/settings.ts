import { readStored, writeStored } from './persisted.js';

/** Player preferences, remembered between visits. */
export interface Settings {
  /** Sound effects; off also silences the music (as in decla.red). */
  sound: boolean;
  music: boolean;
  /** Vibration on hits and death; only offered on touch devices. */
  vibration: boolean;
  /**
   * Global illumination (three-sdf2d's radiance cascades): lamps and projectiles glow as emissive
   * shapes whose light bounces off the planets. Off by default: it costs frame time.
   */
  gi: boolean;
}

export const DEFAULT_SETTINGS: Readonly<Settings> = { sound: true, music: true, vibration: true, gi: false };

/** Reads the remembered settings, falling back to defaults field by field. */
export function loadSettings(): Settings {
  const raw = readStored('settings');
  if (!raw) return { ...DEFAULT_SETTINGS };
  try {
    const parsed = JSON.parse(raw) as Partial<Record<keyof Settings, unknown>>;
    const pick = (key: keyof Settings) =>
      typeof parsed[key] === 'boolean' ? (parsed[key] as boolean) : DEFAULT_SETTINGS[key];
    return { sound: pick('sound'), music: pick('music'), vibration: pick('vibration'), gi: pick('gi') };
  } catch {
    return { ...DEFAULT_SETTINGS };
  }
}

export function saveSettings(settings: Settings): void {
  writeStored('settings', JSON.stringify(settings));
}

/** Reads the remembered player name ('' when none). */
export function loadName(): string {
  return readStored('name') ?? '';
}

export function saveName(name: string): void {
  writeStored('name', name);
}
