import { useId, useState } from 'react';
import { useServices } from '../app/services-context.js';
import { useGameStore } from '../store/context.js';
import { InviteControls } from './InviteControls.js';

/** Touch devices may vibrate; the option is hidden elsewhere. */
const hasTouch = () => typeof navigator !== 'undefined' && navigator.maxTouchPoints > 0;

function Toggle({
  label,
  checked,
  onChange,
}: {
  label: string;
  checked: boolean;
  onChange(v: boolean): void;
}) {
  const id = useId();
  return (
    <div className="toggle">
      <input id={id} type="checkbox" checked={checked} onChange={(e) => onChange(e.target.checked)} />
      <label htmlFor={id}>{label}</label>
    </div>
  );
}

/** Settings: sound, music, vibration (touch only), GI graphics, fullscreen, leave. Remembered in the store. */
export function SettingsPanel() {
  const services = useServices();
  const settings = useGameStore((s) => s.settings);
  const setSetting = useGameStore((s) => s.setSetting);
  const [open, setOpen] = useState(false);
  const panelId = useId();
  const fullscreen = () => {
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
    else void document.documentElement.requestFullscreen?.().catch(() => undefined);
  };
  return (
    <div className="settings">
      <button
        type="button"
        className="settings-button"
        aria-expanded={open}
        aria-controls={panelId}
        aria-label="Settings"
        onClick={(e) => {
          services.sound.click();
          // Closing drops the focus too: a tapped ⚙ would otherwise stay lit after its panel closed.
          if (open) e.currentTarget.blur();
          setOpen(!open);
        }}
      >
        ⚙
      </button>
      {open && (
        <fieldset id={panelId} className="settings-panel">
          <legend className="visually-hidden">Settings</legend>
          <Toggle label="Sound" checked={settings.sound} onChange={(v) => setSetting('sound', v)} />
          <Toggle label="Music" checked={settings.music} onChange={(v) => setSetting('music', v)} />
          {hasTouch() && (
            <Toggle
              label="Vibration"
              checked={settings.vibration}
              onChange={(v) => setSetting('vibration', v)}
            />
          )}
          <Toggle label="GI lighting" checked={settings.gi} onChange={(v) => setSetting('gi', v)} />
          <InviteControls />
          <button type="button" onClick={fullscreen}>
            Fullscreen
          </button>
          <button type="button" className="leave" onClick={() => services.leave()}>
            Leave
          </button>
        </fieldset>
      )}
    </div>
  );
}
