import { Color, type ColorRepresentation } from 'three';
import type { SdfSettings } from 'three-sdf2d';

/** Colour fields of {@link SdfSettings}; props accept any ColorRepresentation for them. */
/** Settings that take any three.js colour representation in props. */
export type SdfColorSettingKeys = 'ambientLight' | 'backgroundColor';

/** `settings` prop of `<SdfLayer>` / `<SdfScene>`: three-sdf2d's settings, colours as ColorRepresentation. */
export type SdfSettingsProp = Partial<Omit<SdfSettings, SdfColorSettingKeys>> & {
  readonly [K in SdfColorSettingKeys]?: ColorRepresentation;
};

/**
 * Copies the settings that changed since `previous` into `settings` (colours in place) and returns
 * whether anything changed. An inline `settings={{ ... }}` object is new at every render; comparing
 * its fields keeps unchanged values (and values the autoscaler set) alone.
 */
export function applySettings(
  settings: SdfSettings,
  next: SdfSettingsProp | undefined,
  previous: Record<string, unknown>,
): boolean {
  if (!next) return false;
  let changed = false;
  const target = settings as unknown as Record<string, unknown>;
  for (const [key, value] of Object.entries(next)) {
    if (value === undefined || (key in previous && Object.is(previous[key], value))) continue;
    previous[key] = value;
    changed = true;
    const current = target[key];
    if (current instanceof Color) current.set(value as ColorRepresentation);
    else target[key] = value;
  }
  return changed;
}
