import { NAME_MAX_LENGTH, validateName } from '@decla-red/game-core';
import { useId } from 'react';
import { useGameStore } from '../store/context.js';

/** Player name, 1–20 characters, saved as you type. */
export function NameField() {
  const name = useGameStore((s) => s.name);
  const setName = useGameStore((s) => s.setName);
  const id = useId();
  const check = validateName(name);
  const error = name.length > 0 && !check.ok ? check.error : null;
  return (
    <div className="name-field">
      <label htmlFor={id}>Your name</label>
      <input
        id={id}
        name="player-name"
        value={name}
        autoComplete="nickname"
        spellCheck={false}
        maxLength={NAME_MAX_LENGTH * 2}
        placeholder="1–20 characters"
        aria-invalid={error !== null}
        aria-describedby={error ? `${id}-error` : undefined}
        onChange={(e) => setName(e.target.value)}
      />
      {error && (
        <p id={`${id}-error`} className="field-error" role="alert">
          {error}
        </p>
      )}
    </div>
  );
}

/** Whether the name in the store may join. */
export function useNameValid(): boolean {
  return useGameStore((s) => validateName(s.name).ok);
}
