import { describe, expect, it } from 'vitest';
import {
  validateClientStats,
  validateInput,
  validateJoinOptions,
  validateName,
  validateView,
} from '../../src/protocol/validate.js';

const goodInput = { seq: 1, moveX: 0.5, moveY: -1, aimX: 1, aimY: 0, shoot: true };

describe('validateName', () => {
  it('accepts 1–20 characters after trimming, counting code points', () => {
    expect(validateName('  Ada ')).toEqual({ ok: true, value: 'Ada' });
    expect(validateName('🤖'.repeat(20)).ok).toBe(true);
    expect(validateName('x'.repeat(21)).ok).toBe(false);
    expect(validateName('   ').ok).toBe(false);
    expect(validateName(42).ok).toBe(false);
  });

  it('rejects control and bidi-override characters', () => {
    expect(validateName('a\u0000b').ok).toBe(false);
    expect(validateName('evil\u202e').ok).toBe(false);
  });

  it('reads join options', () => {
    expect(validateJoinOptions({ playerName: 'Bo', extra: 1 })).toEqual({
      ok: true,
      value: { playerName: 'Bo' },
    });
    expect(validateJoinOptions(null).ok).toBe(false);
    expect(validateJoinOptions([]).ok).toBe(false);
  });
});

describe('validateInput', () => {
  it('accepts a well-formed input and drops extra keys', () => {
    expect(validateInput({ ...goodInput, junk: 'x' })).toEqual({ ok: true, value: goodInput });
  });

  it.each([
    ['not an object', 'input'],
    ['NaN move', { ...goodInput, moveX: Number.NaN }],
    ['infinite aim', { ...goodInput, aimY: Number.POSITIVE_INFINITY }],
    ['move out of range', { ...goodInput, moveY: 1.5 }],
    ['string number', { ...goodInput, moveX: '0.5' }],
    ['missing shoot', { ...goodInput, shoot: undefined }],
    ['numeric shoot', { ...goodInput, shoot: 1 }],
    ['negative seq', { ...goodInput, seq: -1 }],
    ['array', [1, 2, 3]],
  ])('rejects %s', (_label, message) => {
    const result = validateInput(message);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.error.length).toBeGreaterThan(5);
  });
});

describe('validateView and validateClientStats', () => {
  it('bounds the numbers', () => {
    expect(validateView({ width: 3840, height: 2160 }).ok).toBe(true);
    expect(validateView({ width: 0, height: 2160 }).ok).toBe(false);
    expect(validateView({ width: 1e9, height: 1 }).ok).toBe(false);
    expect(validateClientStats({ fps: 60, distanceScale: 0.5, lightsScale: 1 }).ok).toBe(true);
    expect(validateClientStats({ fps: -1, distanceScale: 0.5, lightsScale: 1 }).ok).toBe(false);
    expect(validateClientStats({ fps: 60, distanceScale: 0.5 }).ok).toBe(false);
  });
});
